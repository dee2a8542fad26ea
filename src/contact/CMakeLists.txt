pcavr_module(contact
  SOURCES contact_cell.cpp measurement.cpp runner.cpp scenario.cpp
  DEPS pcavr::core pcavr::sim pcavr::haptics pcavr::estimation)
