pcavr_add_module_tests(sim)
