pcavr_add_module_tests(teleop)
target_compile_definitions(teleop_cli PRIVATE PCAVR_EXE="$<TARGET_FILE:pcavr>")
add_dependencies(teleop_cli pcavr)

# Every shipped scenario is a regression test: `pcavr check` holds it to its expect: block, on
# the scene cloud, on the synthetic Kinect's static capture and on its live 30 Hz frames (seed 1;
# scripts/kinect_sweep runs seeds 1-10). Live-camera runs are labelled live_camera.
file(GLOB pcavr_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/scenarios/*.yaml)
foreach(f IN LISTS pcavr_scenarios)
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME scenario.${name} COMMAND pcavr check ${f} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME scenario.${name}.kinect COMMAND pcavr check ${f} --set cloud.source=kinect WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME scenario.${name}.kinect_live
           COMMAND pcavr check ${f} --set cloud.source=kinect --set cloud.static_cloud=false --set cloud.rate_hz=30
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.${name} scenario.${name}.kinect scenario.${name}.kinect_live PROPERTIES TIMEOUT 900)
  set_tests_properties(scenario.${name}.kinect_live PROPERTIES LABELS live_camera)
endforeach()
# The master-slave link scenarios (config/scenarios/link/): the press task's delay sweep with and
# without passivity control, bursty loss, and reach tasks over a 500 ms round trip; each file
# states its cloud source and is held to its own expect: block.
file(GLOB pcavr_link_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/scenarios/link/*.yaml)
foreach(f IN LISTS pcavr_link_scenarios)
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME scenario.link.${name} COMMAND pcavr check ${f} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.link.${name} PROPERTIES TIMEOUT 900)
endforeach()
# Fault scenarios (issue 16, README "Faults"): one per fault kind, each short (3-5 s simulated);
# pcavr check holds each to its expect: block (forces finite and within the device's ratings,
# the fault recorded and what it did). Run in the Release and the sanitizer suites.
file(GLOB pcavr_fault_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/scenarios/faults/*.yaml)
foreach(f IN LISTS pcavr_fault_scenarios)
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME scenario.faults.${name} COMMAND pcavr check ${f} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.faults.${name} PROPERTIES TIMEOUT 900 LABELS faults)
endforeach()
target_compile_definitions(teleop_study_cli PRIVATE PCAVR_EXE="$<TARGET_FILE:pcavr>")
target_include_directories(teleop_study_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(teleop_study_cli pcavr)

# The quick study is a regression test of the constraints' benefit: run it, then hold its
# summary to the expect: block of config/study/quick.yaml. The output folder is cleared first
# (finished trials would otherwise be reused, and they do not depend on the code).
add_test(NAME study.quick.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_BINARY_DIR}/study_quick)
set_tests_properties(study.quick.clean PROPERTIES FIXTURES_SETUP study_quick_clean)
add_test(NAME study.quick.run
         COMMAND pcavr study config/study/quick.yaml --out ${CMAKE_BINARY_DIR}/study_quick --no-plots --quiet --jobs 2
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME study.quick.check COMMAND pcavr check --study ${CMAKE_BINARY_DIR}/study_quick
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(study.quick.run PROPERTIES FIXTURES_SETUP study_quick FIXTURES_REQUIRED study_quick_clean TIMEOUT 600)
set_tests_properties(study.quick.check PROPERTIES FIXTURES_REQUIRED study_quick)

# The default 600-trial study, held to the expect: block of config/study/paper.yaml (what the
# fitted operators predict for Environment II), so that a change that moves the study's result
# cannot land unnoticed. Release builds only: under the sanitizers it would take an hour.
if(NOT PCAVR_SANITIZE)
  add_test(NAME study.paper.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_BINARY_DIR}/study_paper)
  set_tests_properties(study.paper.clean PROPERTIES FIXTURES_SETUP study_paper_clean)
  add_test(NAME study.paper.run
           COMMAND pcavr study config/study/paper.yaml --out ${CMAKE_BINARY_DIR}/study_paper --no-plots --quiet --jobs 2
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME study.paper.check COMMAND pcavr check --study ${CMAKE_BINARY_DIR}/study_paper
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(study.paper.run PROPERTIES FIXTURES_SETUP study_paper FIXTURES_REQUIRED study_paper_clean
                       TIMEOUT 1800 RUN_SERIAL TRUE)
  set_tests_properties(study.paper.check PROPERTIES FIXTURES_REQUIRED study_paper)
endif()

# Golden outputs: the SHA-256 of every shipped scenario's trajectory.csv and metrics.json, on
# both cloud sources (the Kinect's static capture), and of the quick study's summary.csv. A
# refactor leaves them as they are (tests/teleop/golden/check_outputs.sh says how a change that
# moves results updates them).
set(pcavr_golden ${PROJECT_SOURCE_DIR}/tests/teleop/golden/check_outputs.sh)
foreach(f IN LISTS pcavr_scenarios)
  get_filename_component(name ${f} NAME_WE)
  foreach(source IN ITEMS scene kinect)
    add_test(NAME golden.${name}.${source}
             COMMAND bash ${pcavr_golden} run $<TARGET_FILE:pcavr> ${f} ${source} ${CMAKE_BINARY_DIR}/golden
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(golden.${name}.${source} PROPERTIES TIMEOUT 600)
  endforeach()
endforeach()
add_test(NAME golden.study_quick COMMAND bash ${pcavr_golden} file study_quick/summary.csv ${CMAKE_BINARY_DIR}/study_quick/summary.csv)
set_tests_properties(golden.study_quick PROPERTIES FIXTURES_REQUIRED study_quick)

# The loop stays simple enough to change safely: no function in src/teleop longer than 80 lines.
file(GLOB pcavr_teleop_cpp CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/teleop/*.cpp)
add_test(NAME teleop.function_lengths COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/function_lengths -n 80 ${pcavr_teleop_cpp})

# The UDP master on the loopback interface (tests/teleop/udp_loopback.py): the example master
# drives the link scenario udp_free_env1 over UDP to the in-process run's result; bad datagrams
# are counted and dropped; a master that falls silent ends the run with a device-loss fault; no
# master is exit 3, a bad --master URL exit 2. Wall-clock runs: serial, each bounded.
foreach(check IN ITEMS match bad_input master_loss no_master bad_url)
  add_test(NAME udp.loopback.${check}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/teleop/udp_loopback.py $<TARGET_FILE:pcavr> ${check}
                   ${CMAKE_BINARY_DIR}/udp_loopback
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(udp.loopback.${check} PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE LABELS udp)
endforeach()
