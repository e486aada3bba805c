# The API reference (issue 14): `cmake --build build --target docs` runs doxygen with the Doxyfile
# at the top of the tree into build/docs/api/html. The test below runs it with warnings as errors
# over SHAPETF_DOCUMENTED_HEADERS: every installed public header (ShapeTF.h and the folders of
# SHAPETF_PUBLIC_DIRS), so a new header is checked from the start, except those of
# SHAPETF_DOCS_PENDING, whose members are not yet all documented (docs/getting-started.md).
find_program(SHAPETF_DOXYGEN doxygen)
# Every public header is documented member by member; a header added while its docs are being
# written may be listed here for a while.
set(SHAPETF_DOCS_PENDING)
set(SHAPETF_DOCUMENTED_HEADERS ShapeTF.h)
foreach(dir IN LISTS SHAPETF_PUBLIC_DIRS)
  file(GLOB dir_headers RELATIVE "${CMAKE_SOURCE_DIR}" CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/${dir}/*.h")
  list(APPEND SHAPETF_DOCUMENTED_HEADERS ${dir_headers})
endforeach()
if(SHAPETF_DOCS_PENDING)
  list(REMOVE_ITEM SHAPETF_DOCUMENTED_HEADERS ${SHAPETF_DOCS_PENDING})
endif()
list(SORT SHAPETF_DOCUMENTED_HEADERS)
set(shapetf_doxygen_args
    -DDOXYGEN=${SHAPETF_DOXYGEN} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DGENERATED_DIR=${SHAPETF_GENERATED_INCLUDE})
add_custom_target(docs
  COMMAND ${CMAKE_COMMAND} ${shapetf_doxygen_args} -DOUTPUT_DIR=${CMAKE_BINARY_DIR}/docs/api -DMODE=reference
          -P ${CMAKE_SOURCE_DIR}/cmake/RunDoxygen.cmake
  COMMENT "API reference (doxygen) into ${CMAKE_BINARY_DIR}/docs/api/html" VERBATIM)
if(SHAPETF_BUILD_TESTS)
  string(REPLACE ";" "," shapetf_checked "${SHAPETF_DOCUMENTED_HEADERS}")
  add_test(NAME "docs: Doxygen warning-free on the documented public headers"
           COMMAND ${CMAKE_COMMAND} ${shapetf_doxygen_args} -DOUTPUT_DIR=${CMAKE_BINARY_DIR}/docs/api-check
                   -DMODE=check "-DHEADERS=${shapetf_checked}" -P ${CMAKE_SOURCE_DIR}/cmake/RunDoxygen.cmake)
  set_tests_properties("docs: Doxygen warning-free on the documented public headers" PROPERTIES
                       TIMEOUT 300 SKIP_REGULAR_EXPRESSION "doxygen not found")
endif()
