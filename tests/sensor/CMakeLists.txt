pcavr_add_module_tests(sensor DEPS pcavr::cloud pcavr::sim)
