# Scenario files, the closed loop and its clock, metrics, recorder, checks.
file(GLOB pcavr_teleop_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pcavr_module(teleop SOURCES ${pcavr_teleop_sources}
  DEPS pcavr::core pcavr::sim pcavr::cloud pcavr::haptics pcavr::operator pcavr::estimation pcavr::contact pcavr::sensor)
target_link_libraries(pcavr_teleop PRIVATE ${OpenCV_LIBS})
target_include_directories(pcavr_teleop SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
