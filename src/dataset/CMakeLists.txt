# Synthetic teleoperation datasets (pcavr dataset): spec, randomised worlds, episodes, HDF5 files,
# runner (jobs, shards, resume, merge), replay and info. HDF5, TinyXML and OpenCV stay private.
find_package(HDF5 REQUIRED COMPONENTS C)
# LZF (h5_lzf.cpp) from the sources Debian's liblzf-dev ships, built with the hash table cleared
# on every call (INIT_HTAB): the library leaves it uninitialised, so the same chunk could
# compress to other bytes, and equal content must give equal files. STRICT_ALIGN: its one
# unaligned u16 load (an equality test of two bytes, so the same bytes out) compares bytewise,
# which UBSan accepts.
add_library(pcavr_lzf STATIC /usr/src/liblzf/lzf_c.c /usr/src/liblzf/lzf_d.c)
target_compile_definitions(pcavr_lzf PRIVATE INIT_HTAB=1 STRICT_ALIGN=1)
target_include_directories(pcavr_lzf SYSTEM PUBLIC /usr/include/liblzf)
# ISA-L's igzip (Debian's libisal-dev) deflates the camera's gzip-1 chunks (h5_deflate.cpp).
find_library(PCAVR_ISAL isal REQUIRED)
find_package(ZLIB REQUIRED)
file(GLOB pcavr_dataset_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pcavr_module(dataset SOURCES ${pcavr_dataset_sources} DEPS pcavr::core pcavr::sim pcavr::cloud pcavr::sensor pcavr::contact pcavr::teleop)
target_include_directories(pcavr_dataset SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(pcavr_dataset PRIVATE ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES} PkgConfig::TINYXML pcavr_lzf ${PCAVR_ISAL} ZLIB::ZLIB ${OpenCV_LIBS})
target_include_directories(pcavr_dataset SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(pcavr_dataset PRIVATE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
