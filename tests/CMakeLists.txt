find_package(Catch2 2 REQUIRED)
include(Catch)
# A time limit for every test that sets none itself, so that a hang fails one named test instead
# of stopping the run. Far above the slowest test under ASan on a loaded 2-core machine.
set(SHAPETF_TEST_TIMEOUT 900 CACHE STRING "Seconds a test may run unless it sets its own TIMEOUT")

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

# Every test source includes Catch2's single header (17,000 lines); precompiled once per layer it
# takes about a quarter off each test file's compile time (gcc and clang, -O2 -g1). Off by
# default: ccache (the everyday build) does not cache sources built with a precompiled header
# unless its sloppiness allows it; CI (scripts/test-all.sh) builds from scratch and turns it on.
option(SHAPETF_PRECOMPILE_TEST_HEADERS "Precompile Catch2's header for each test layer" OFF)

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
  if(SHAPETF_PRECOMPILE_TEST_HEADERS)
    target_precompile_headers(${target} PRIVATE <catch2/catch.hpp>)
  endif()
  if(TARGET shapetf)
    add_dependencies(${target} shapetf)
  endif()
  # -w NoTests: a ctest entry that matches no test case fails. (catch_discover_tests splits names
  # at ';', so a TEST_CASE named with one became two entries that matched nothing and passed.)
  catch_discover_tests(${target} TEST_PREFIX "${layer}: " EXTRA_ARGS -w NoTests
    PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "SHAPETF_SOURCE_DIR=${CMAKE_SOURCE_DIR}" TIMEOUT ${SHAPETF_TEST_TIMEOUT})
endfunction()

shapetf_test_layer(core)
# The reader tests write gzip files and synthesize DICOM series with GDCM's writer.
target_link_libraries(shapetf_core_tests PRIVATE gdcmMSFF ZLIB::ZLIB)
target_include_directories(shapetf_core_tests SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
shapetf_test_layer(coin)
shapetf_test_layer(cli)
# The 2D-TF render tests decode the PNGs that `shapetf render` writes.
target_link_libraries(shapetf_cli_tests PRIVATE simage)
shapetf_test_layer(data)
shapetf_test_layer(editor)
# Offscreen GL renders (EGL, no X display) compared with CPU references.
shapetf_test_layer(image)
# The shipped networks (iv/networks), rendered offscreen and compared with tests/reference.
shapetf_test_layer(networks simage)
# Presets of 3D Slicer, ParaView and VTK in and out (docs/interop.md).
shapetf_test_layer(interop)
# VTK's own vtkPiecewiseFunction/vtkColorTransferFunction built from `shapetf export --format vtk`,
# against the LUT; exits 77 (skipped) where Debian's python3-vtk9 is not installed.
add_test(NAME "interop: VTK builds the exported TF equal to the LUT"
         COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/tests/interop/vtk_check.py" "$<TARGET_FILE:shapetf>"
                 "${CMAKE_SOURCE_DIR}/iv/tf/cta_01.iv" "${CMAKE_SOURCE_DIR}/iv/tf/pca_A.iv"
                 "${CMAKE_SOURCE_DIR}/iv/tf/aneurism_vessels.iv" "${CMAKE_SOURCE_DIR}/iv/presets/CT-AAA.iv"
                 "${CMAKE_SOURCE_DIR}/iv/presets/CT-Fat.iv" "${CMAKE_SOURCE_DIR}/iv/presets/MR-Angio.iv"
                 "${CMAKE_BINARY_DIR}/test-tmp/vtk-check")
set_tests_properties("interop: VTK builds the exported TF equal to the LUT" PROPERTIES SKIP_RETURN_CODE 77)

# Python scripting (python/shapetf, docs/examples) with Debian's python3 and Pivy; exits 77 (skipped)
# where Pivy is not importable.
add_test(NAME "python: pca_slider example" COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/tests/python/test_pca_example.py")
set_tests_properties("python: pca_slider example" PROPERTIES SKIP_RETURN_CODE 77
  ENVIRONMENT "SHAPETF_LIBRARY=$<TARGET_FILE:ShapeTF>")
add_test(NAME "python: ShapeTF classes, enum constants, read_iv messages, one renderer"
         COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/tests/python/test_pivy_classes.py")
set_tests_properties("python: ShapeTF classes, enum constants, read_iv messages, one renderer" PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 120 ENVIRONMENT "SHAPETF_LIBRARY=$<TARGET_FILE:ShapeTF>")
add_test(NAME "python: 2D-TF classes, tf2d.iv's SoLut holds N x M entries, pca2d.iv's slider writes a 2D TF"
         COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/tests/python/test_tf2d_network.py")
set_tests_properties("python: 2D-TF classes, tf2d.iv's SoLut holds N x M entries, pca2d.iv's slider writes a 2D TF" PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 60 ENVIRONMENT "SHAPETF_LIBRARY=$<TARGET_FILE:ShapeTF>")
add_test(NAME "python: read_iv refuses 3D Studio and other non-Inventor files"
         COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/tests/python/test_read_iv_formats.py")
set_tests_properties("python: read_iv refuses 3D Studio and other non-Inventor files" PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 60 ENVIRONMENT "SHAPETF_LIBRARY=$<TARGET_FILE:ShapeTF>")

# shapetf-view under a virtual X server, scripted through its GUI and PCA fields (--self-test).
if(TARGET shapetf-view)
  find_program(SHAPETF_XVFB_RUN xvfb-run)
  if(SHAPETF_XVFB_RUN)
    # Under the sanitizers the self-test runs on pca.iv with trilinear instead of cubic samples
    # (and the 128^3 phantom):
    # the view is drawn by the CPU ray caster, whose cubic path (about five times the cost per
    # pixel under ASan) took most of this test's time there, and which the image and CLI tests
    # check under the sanitizers; the app's own code and the checks are the same.
    set(shapetf_app_network "")
    if(SHAPETF_SANITIZE)
      file(READ "${CMAKE_SOURCE_DIR}/iv/networks/pca.iv" shapetf_pca_network)
      string(FIND "${shapetf_pca_network}" "interpolation CUBIC" shapetf_cubic_at)
      if(shapetf_cubic_at GREATER -1)
        string(REPLACE "interpolation CUBIC" "interpolation LINEAR" shapetf_pca_network "${shapetf_pca_network}")
        # And the 128^3 phantom (its generation at 256^3 under ASan would be a large part of the test).
        string(REPLACE "phantomSize 256 phantomPointSpread 2" "phantomSize 128" shapetf_pca_network "${shapetf_pca_network}")
        set(shapetf_app_network "${CMAKE_CURRENT_BINARY_DIR}/pca-linear.iv")
        file(WRITE "${shapetf_app_network}" "${shapetf_pca_network}")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/iv/networks/pca.iv")
      endif()
    endif()
    add_test(NAME "app: shapetf-view --self-test under xvfb-run"
             COMMAND "${SHAPETF_XVFB_RUN}" -a -s "-screen 0 1600x1000x24"
                     "$<TARGET_FILE:shapetf-view>" ${shapetf_app_network} --self-test --out "${CMAKE_BINARY_DIR}/test-tmp/app-self-test")
    set_tests_properties("app: shapetf-view --self-test under xvfb-run" PROPERTIES TIMEOUT 300)
    # The 2D PCA network in the app: the 2D editor, two sliders writing the SoTFParams2D, the view.
    add_test(NAME "app: shapetf-view --self-test on iv/networks/pca2d.iv"
             COMMAND "${SHAPETF_XVFB_RUN}" -a -s "-screen 0 1600x1000x24"
                     "$<TARGET_FILE:shapetf-view>" "${CMAKE_SOURCE_DIR}/iv/networks/pca2d.iv" --self-test)
    set_tests_properties("app: shapetf-view --self-test on iv/networks/pca2d.iv" PROPERTIES TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "slider move changes the TF \\(18 parameters\\).*PASSED")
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
                           "app: shapetf-view --self-test on iv/networks/pca2d.iv"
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
# The orientation image test writes a DICOM series with GDCM's writer.
target_link_libraries(shapetf_image_tests PRIVATE gdcmMSFF)
target_include_directories(shapetf_image_tests SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
# The default time limit for the tests added with add_test here that set none (the Catch2 layers
# get it through catch_discover_tests above).
get_property(shapetf_plain_tests DIRECTORY PROPERTY TESTS)
foreach(t IN LISTS shapetf_plain_tests)
  get_test_property("${t}" TIMEOUT t_timeout)
  if(NOT t_timeout)
    set_tests_properties("${t}" PROPERTIES TIMEOUT ${SHAPETF_TEST_TIMEOUT})
  endif()
endforeach()
add_subdirectory(bench)
# internal/GlslProgram is hidden inside the library, so its test builds its own copy of it.
target_sources(shapetf_image_tests PRIVATE "${CMAKE_SOURCE_DIR}/internal/GlslProgram.cpp")
target_link_libraries(shapetf_image_tests PRIVATE OpenGL::GL)
# The shared `shapetf` runner of the tests that compare what several runs wrote.
target_sources(shapetf_test_main PRIVATE support/ShapetfRunner.cpp)
# Long tests first under ctest -j (see TestCosts.cmake for the Catch2 tests; the COST values are
# seconds under ASan on the 2-core CI machine).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/TestCosts.cmake")
set_tests_properties("interop: VTK builds the exported TF equal to the LUT" PROPERTIES COST 8)
if(TEST "app: shapetf-view --self-test under xvfb-run")
  set_tests_properties("app: shapetf-view --self-test under xvfb-run" PROPERTIES COST 90)
  set_tests_properties("app: shapetf-view --self-test on iv/networks/pca2d.iv" PROPERTIES COST 46)
  set_tests_properties("app: a crashed session's autosave is restored at the next start" PROPERTIES COST 17)
  # The costs start the app tests together; two `xvfb-run -a` started at once can pick the same
  # display number, so they take turns.
  set_tests_properties("app: shapetf-view --self-test under xvfb-run"
                       "app: shapetf-view --self-test on iv/networks/pca2d.iv"
                       "app: a crashed session's autosave is restored at the next start"
                       PROPERTIES RESOURCE_LOCK xvfb-run)
endif()
