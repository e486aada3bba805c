find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 runner (with Coin and ShapeTF initialized) shared by every test executable.
add_library(shapetf_test_main OBJECT support/TestMain.cpp support/TestSupport.cpp)
target_link_libraries(shapetf_test_main PUBLIC ShapeTF::ShapeTF Catch2::Catch2)
target_include_directories(shapetf_test_main PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(shapetf_test_main PUBLIC
  SHAPETF_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SHAPETF_DATA_DIR="${SHAPETF_DATA_DIR}"
  SHAPETF_BINARY_DIR="${CMAKE_BINARY_DIR}"
  SHAPETF_CLI="$<TARGET_FILE:shapetf>"
  SHAPETF_LIBRARY="$<TARGET_FILE:ShapeTF>")

# A test layer is a folder of tests/ built into one executable, each test case its own ctest test.
# Tests that need ../shared/data exit with 77 when it is missing, which ctest reports as skipped.
function(shapetf_test_layer layer)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp")
  if(NOT sources)
    return()
  endif()
  set(target shapetf_${layer}_tests)
  add_executable(${target} ${sources} $<TARGET_OBJECTS:shapetf_test_main>)
  target_link_libraries(${target} PRIVATE shapetf_test_main ${CMAKE_DL_LIBS} ${ARGN})
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(TARGET shapetf)
    add_dependencies(${target} shapetf)
  endif()
  catch_discover_tests(${target} TEST_PREFIX "${layer}: "
    PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "SHAPETF_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endfunction()

shapetf_test_layer(core)
# The reader tests write gzip files and synthesize DICOM series with GDCM's writer.
target_link_libraries(shapetf_core_tests PRIVATE gdcmMSFF ZLIB::ZLIB)
target_include_directories(shapetf_core_tests SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
shapetf_test_layer(coin)
shapetf_test_layer(cli)
shapetf_test_layer(data)
shapetf_test_layer(editor)
# Offscreen GL renders (EGL, no X display) compared with CPU references.
shapetf_test_layer(image)
# The shipped networks (iv/networks), rendered offscreen and compared with tests/reference.
shapetf_test_layer(networks simage)

# Python scripting (python/shapetf, docs/examples) with Debian's python3 and Pivy; exits 77 (skipped)
# where Pivy is not importable.
add_test(NAME "python: pca_slider example" COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/tests/python/test_pca_example.py")
set_tests_properties("python: pca_slider example" PROPERTIES SKIP_RETURN_CODE 77
  ENVIRONMENT "SHAPETF_LIBRARY=$<TARGET_FILE:ShapeTF>")

# shapetf-view under a virtual X server, scripted through its GUI and PCA fields (--self-test).
if(TARGET shapetf-view)
  find_program(SHAPETF_XVFB_RUN xvfb-run)
  if(SHAPETF_XVFB_RUN)
    add_test(NAME "app: shapetf-view --self-test under xvfb-run"
             COMMAND "${SHAPETF_XVFB_RUN}" -a -s "-screen 0 1600x1000x24"
                     "$<TARGET_FILE:shapetf-view>" --self-test --out "${CMAKE_BINARY_DIR}/test-tmp/app-self-test")
    set_tests_properties("app: shapetf-view --self-test under xvfb-run" PROPERTIES TIMEOUT 300)
    add_test(NAME "app: a crashed session's autosave is restored at the next start"
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/app/autosave-recovery.sh" "$<TARGET_FILE:shapetf-view>"
                     "${CMAKE_BINARY_DIR}/test-tmp/app-autosave")
    set_tests_properties("app: a crashed session's autosave is restored at the next start" PROPERTIES
                         TIMEOUT 300 PASS_REGULAR_EXPRESSION "autosave recovery: passed")
    if(SHAPETF_SANITIZE)
      # Under the sanitizers the app still runs with AddressSanitizer and UBSan, but without the
      # leak check: Qt, D-Bus and Mesa's DRI driver keep process-lifetime allocations, some in
      # modules unloaded before exit that LeakSanitizer cannot name. The app's classes are plain
      # Qt widgets over the nodes, whose leaks the other layers check.
      set_tests_properties("app: shapetf-view --self-test under xvfb-run"
                           "app: a crashed session's autosave is restored at the next start"
                           PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    endif()
  endif()
endif()

# The consumer is an outside, uninstrumented program: it cannot link a sanitized library.
if(NOT SHAPETF_SANITIZE)
  add_subdirectory(consumer)
endif()
add_subdirectory(fuzz)
add_subdirectory(bench)
