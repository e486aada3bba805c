# Fuzz harnesses (issue: hardening). Each harness is built twice:
#  - always, as a regression runner over its seed corpus and kept crash inputs (ctest tests);
#  - with SHAPETF_BUILD_FUZZERS=ON and clang, as a libFuzzer executable (scripts/run-fuzzers.sh).
# Every kept input is its own ctest test with a time limit, so an input that hangs again fails
# one named test (issue 10). The limit is far above the slowest input under ASan on a loaded
# 2-core machine (docs/hardening.md has the measurement).
set(SHAPETF_FUZZ_INPUT_TIMEOUT 60 CACHE STRING "Seconds one kept fuzz input may take in the regression tests")
file(GLOB harnesses CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz*.cpp")
foreach(source IN LISTS harnesses)
  get_filename_component(name "${source}" NAME_WE)
  string(REGEX REPLACE "^Fuzz" "" short "${name}")
  string(TOLOWER "${short}" short)
  add_executable(regress_${short} "${source}" RegressionMain.cpp)
  target_link_libraries(regress_${short} PRIVATE ShapeTF::ShapeTF ZLIB::ZLIB)
  target_compile_options(regress_${short} PRIVATE -Wall -Wextra)
  add_test(NAME "fuzz-regression: ${short} seed corpus"
           COMMAND regress_${short} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short}")
  set_tests_properties("fuzz-regression: ${short} seed corpus" PROPERTIES TIMEOUT ${SHAPETF_FUZZ_INPUT_TIMEOUT})
  file(GLOB kept CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${short}/*")
  list(FILTER kept EXCLUDE REGEX "/\\.keep$")
  foreach(input IN LISTS kept)
    get_filename_component(input_name "${input}" NAME)
    set(test "fuzz-regression: ${short}/${input_name}")
    add_test(NAME "${test}" COMMAND regress_${short} "${input}")
    set_tests_properties("${test}" PROPERTIES TIMEOUT ${SHAPETF_FUZZ_INPUT_TIMEOUT})
  endforeach()
  if(SHAPETF_BUILD_FUZZERS)
    add_executable(fuzz_${short} "${source}")
    target_link_libraries(fuzz_${short} PRIVATE ShapeTF::ShapeTF ZLIB::ZLIB)
    target_compile_options(fuzz_${short} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${short} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

# What the .iv readers accept (issue 10): each format Coin would hang on or read is refused.
shapetf_test_layer(formats ZLIB::ZLIB)
