# Fuzz harnesses (issue: hardening). Each harness is built twice:
#  - always, as a regression runner over its seed corpus and kept crash inputs (a ctest test);
#  - with SHAPETF_BUILD_FUZZERS=ON and clang, as a libFuzzer executable (scripts/run-fuzzers.sh).
file(GLOB harnesses CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz*.cpp")
foreach(source IN LISTS harnesses)
  get_filename_component(name "${source}" NAME_WE)
  string(REGEX REPLACE "^Fuzz" "" short "${name}")
  string(TOLOWER "${short}" short)
  add_executable(regress_${short} "${source}" RegressionMain.cpp)
  target_link_libraries(regress_${short} PRIVATE ShapeTF::ShapeTF ZLIB::ZLIB)
  target_compile_options(regress_${short} PRIVATE -Wall -Wextra)
  add_test(NAME "fuzz-regression: ${short} seed corpus and kept crash inputs"
           COMMAND regress_${short} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short}"
                   "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${short}")
  if(SHAPETF_BUILD_FUZZERS)
    add_executable(fuzz_${short} "${source}")
    target_link_libraries(fuzz_${short} PRIVATE ShapeTF::ShapeTF ZLIB::ZLIB)
    target_compile_options(fuzz_${short} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${short} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
