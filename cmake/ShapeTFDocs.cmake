# The API reference (issue 14): `cmake --build build --target docs` runs doxygen with the Doxyfile
# at the top of the tree into build/docs/api/html. The test below runs it with warnings as errors
# over SHAPETF_DOCUMENTED_HEADERS, the public headers whose every public member is documented
# (docs/getting-started.md names the ones still to do).
find_program(SHAPETF_DOXYGEN doxygen)
set(SHAPETF_DOCUMENTED_HEADERS
    nodes/IvFile.h nodes/SessionAutosave.h nodes/SoGlobalLUT.h nodes/SoLut.h nodes/SoTFExaminer.h
    nodes/SoTFParams1D.h
    engines/SoLUT1D.h
    nodes/SoTrapezoid2D.h nodes/SoTFParams2D.h engines/SoLUT2D.h
    elements/SoLoadedVolumeElement.h elements/SoLutElement.h
    nodes/SoTFVolumeShape.h nodes/SoTFVolumeDetail.h core/VolumePick.h)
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
