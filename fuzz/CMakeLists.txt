# libFuzzer targets, built only in the Clang fuzz tree (FFCONFORM_FUZZ=ON, root CMakeLists.txt; tools/fuzz.sh
# configures build/fuzz). Each links the instrumented library whose input reader it drives:
#   parser_fuzz      case text -> parser -> the reference context (double tier), bounded work per input
#   deviations_fuzz  deviation-list text -> parse_deviations (golden/deviations/*.txt)
#   results_fuzz     results.json text -> results_from_json -> JSON and JUnit again (what `ffconform report` reads)
if(FFCONFORM_FUZZ)
  function(ff_fuzz_target name lib)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${lib} ff_warnings)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endfunction()
  ff_fuzz_target(parser_fuzz ff_play)
  ff_fuzz_target(deviations_fuzz ff_judge)
  ff_fuzz_target(results_fuzz ff_report)
endif()
