pcavr_module(estimation
  SOURCES affrls.cpp bsls.cpp ewrls.cpp
  DEPS pcavr::core)
