# Synthetic teleoperation datasets (pcavr dataset): spec, randomised worlds, episodes, HDF5 files,
# runner (jobs, shards, resume, merge), replay and info. HDF5, TinyXML and OpenCV stay private.
find_package(HDF5 REQUIRED COMPONENTS C)
file(GLOB pcavr_dataset_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pcavr_module(dataset SOURCES ${pcavr_dataset_sources} DEPS pcavr::core pcavr::sim pcavr::cloud pcavr::sensor pcavr::contact pcavr::teleop)
target_include_directories(pcavr_dataset SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(pcavr_dataset PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES} PkgConfig::TINYXML ${OpenCV_LIBS})
target_include_directories(pcavr_dataset SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(pcavr_dataset PRIVATE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
