# Unit tests sit beside the code (ref/*_test.cpp, harness/*_test.cpp) and share one thin main.
# One executable per test file, so a file's tests build and run on their own (`ninja lighting_test`).
add_library(ff_test_main OBJECT test_main.cpp)
target_link_libraries(ff_test_main PUBLIC GTest::gtest GTest::gmock)

function(ff_add_unit_tests dir lib)
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(src ${sources})
    get_filename_component(target ${src} NAME_WE)
    add_executable(${target} ${src} $<TARGET_OBJECTS:ff_test_main>)
    target_link_libraries(${target} PRIVATE ${lib} GTest::gtest GTest::gmock ff_warnings ff_strict_fp)
    target_compile_definitions(${target} PRIVATE FF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               FF_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;${dir}")
  endforeach()
endfunction()
ff_add_unit_tests(ref ffref)
ff_add_unit_tests(harness ffharness)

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
                 ${PROJECT_BINARY_DIR}/report-browser)
set_tests_properties(report/browser PROPERTIES LABELS "report" SKIP_RETURN_CODE 77 TIMEOUT 90)
# The same checks on the report of a real run (OSMesa and a mutant over the seed cases and three more).
if(FFCONFORM_WITH_GL)
  add_test(NAME report/browser-real
           COMMAND ${PROJECT_SOURCE_DIR}/tests/report_browser_test.sh --real $<TARGET_FILE:ffconform>
                   ${PROJECT_BINARY_DIR}/report-browser-real
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(report/browser-real PROPERTIES LABELS "report" SKIP_RETURN_CODE 77 TIMEOUT 180)
endif()
# --- end report browser test ---
