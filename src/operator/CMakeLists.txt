# The master side: haptic device model, master-slave mapping (paper 000 eq. 2) and operators.
file(GLOB pcavr_operator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pcavr_module(operator SOURCES ${pcavr_operator_sources} DEPS pcavr::core pcavr::haptics)
