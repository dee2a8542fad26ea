# Point clouds: the shared cloud type, PCD I/O, filters, registration, segmentation, spatial index.
# Every .cpp in this folder belongs to the module.
file(GLOB pcavr_cloud_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pcavr_module(cloud SOURCES ${pcavr_cloud_sources} DEPS pcavr::core)
# PCL and OpenCV are private: their headers stay inside this module's .cpp files.
target_include_directories(pcavr_cloud SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(pcavr_cloud PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(pcavr_cloud PRIVATE pcl_common pcl_io pcl_kdtree pcl_octree pcl_search pcl_filters ${OpenCV_LIBS})
