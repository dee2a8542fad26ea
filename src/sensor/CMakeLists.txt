# Synthetic Kinect: offscreen OSMesa rendering through MuJoCo, the Kinect v1 noise model, ground
# truth from the simulation. Uses the cloud module's plain image and cloud types (headers only).
file(GLOB pcavr_sensor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pcavr_module(sensor SOURCES ${pcavr_sensor_sources} DEPS pcavr::core pcavr::sim pcavr::cloud mujoco::mujoco PkgConfig::OSMESA)
target_link_libraries(pcavr_sensor PRIVATE ${OpenCV_LIBS})
