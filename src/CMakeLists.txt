# Each module is a folder with its own CMakeLists.txt defining pcavr_<module> via pcavr_module().
# Dependencies point down the list in docs/architecture.md ("Modules and their dependencies"):
# core, sim, cloud, estimation, sensor, haptics, contact, operator, teleop, app.
file(GLOB pcavr_module_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS pcavr_module_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
