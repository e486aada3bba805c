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

add_subdirectory(consumer)
add_subdirectory(fuzz)
