# Whole-system tests: hostile inputs, determinism across -j, the tiers against the oracle, the report
# fixture, real GL contexts.
ff_unit_tests(ff_run hostile_test.cpp determinism_test.cpp tiers_test.cpp report_fixture_test.cpp
              gl_context_test.cpp gate_test.cpp rules_test.cpp containment_test.cpp)

# Conformance: every case file is one ctest test, discovered at configure time, labelled by folder.
# Adding a file under cases/ adds a test the next time CMake runs; no C++ change.
file(GLOB_RECURSE ff_case_files CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/cases ${PROJECT_SOURCE_DIR}/cases/*.case)
set(FF_BACKENDS "osmesa,egl" CACHE STRING "Backends each case test runs against")
foreach(case ${ff_case_files})
  get_filename_component(folder ${case} DIRECTORY)
  string(REGEX REPLACE "\\.case$" "" name ${case})
  add_test(NAME case/${name}
           COMMAND ffconform run cases/${case} --backend ${FF_BACKENDS}
                   --out ${PROJECT_BINARY_DIR}/case-results/${name} --quiet --require-agreement
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(case/${name} PROPERTIES LABELS "case;${folder}" TIMEOUT 120)
endforeach()

# --- report browser test ---
# report.html in headless Chromium (tests/report_browser_test.sh): DOM counts against results.json,
# images decoded, URL-hash filter and sort, a screenshot. Exit 77 (skipped) where Chromium is absent.
add_test(NAME report/browser
         COMMAND ${PROJECT_SOURCE_DIR}/tests/report_browser_test.sh $<TARGET_FILE:report_fixture_test>
                 $<TARGET_FILE:ffconform> ${PROJECT_BINARY_DIR}/report-browser)
set_tests_properties(report/browser PROPERTIES LABELS "report" SKIP_RETURN_CODE 77 TIMEOUT 600)
# The same checks on the report of a real run (OSMesa and a mutant over the seed cases and three more).
if(FFCONFORM_WITH_GL)
  add_test(NAME report/browser-real
           COMMAND ${PROJECT_SOURCE_DIR}/tests/report_browser_test.sh --real $<TARGET_FILE:ffconform>
                   ${PROJECT_BINARY_DIR}/report-browser-real
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(report/browser-real PROPERTIES LABELS "report" SKIP_RETURN_CODE 77 TIMEOUT 600)
  # `report --baseline` on two real runs differing by one planted regression; their JUnit as GitLab reads it.
  add_test(NAME report/baseline
           COMMAND ${PROJECT_SOURCE_DIR}/tests/report_baseline_test.sh $<TARGET_FILE:ffconform>
                   ${PROJECT_BINARY_DIR}/report-baseline
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(report/baseline PROPERTIES LABELS "report" TIMEOUT 300)
  # Each case explore reduces reproduces its signature when judged again as a case file.
  add_test(NAME explore/reproduce
           COMMAND ${PROJECT_SOURCE_DIR}/tests/explore_reproduce_test.sh $<TARGET_FILE:ffconform>
                   ${PROJECT_BINARY_DIR}/explore-reproduce
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(explore/reproduce PROPERTIES LABELS "explore" TIMEOUT 900)
  # The main job's report: size and time to interactive measured (runs the whole catalogue, minutes).
  add_test(NAME report/browser-main
           COMMAND ${PROJECT_SOURCE_DIR}/tests/report_browser_test.sh --main $<TARGET_FILE:ffconform>
                   ${PROJECT_BINARY_DIR}/report-browser-main
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(report/browser-main PROPERTIES LABELS "report;main" SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
# --- end report browser test ---

# The include graph has no arrow that runs from a lower layer to a higher one (tools/check_layers.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)  # tools/bootstrap.sh installs it
add_test(NAME layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS "unit;tests")

# Every ```case example in the case-format page is a case that `ffconform check` accepts.
add_test(NAME doc-examples COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_doc_examples.py
                                   $<TARGET_FILE:ffconform> ${PROJECT_SOURCE_DIR}/docs/case-format.md)
set_tests_properties(doc-examples PROPERTIES LABELS "unit;tests")
