# Installs ShapeTF into a temporary prefix and builds a tiny outside Coin program against it
# with find_package(ShapeTF CONFIG REQUIRED), then runs it.
add_test(NAME "install: outside consumer builds and runs against an installed ShapeTF"
  COMMAND ${CMAKE_COMMAND}
    -DBINARY_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DEXAMPLES_DIR=${CMAKE_SOURCE_DIR}/docs/examples
    -DWORK_DIR=${CMAKE_BINARY_DIR}/consumer-test
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake)
set_tests_properties("install: outside consumer builds and runs against an installed ShapeTF" PROPERTIES TIMEOUT 600)
# Installed tools and the Python module run from a moved prefix and from the extracted DEB (issue 14).
find_program(SHAPETF_DPKG_DEB dpkg-deb)
if(SHAPETF_DPKG_DEB)
  set(shapetf_package ON)
else()
  set(shapetf_package OFF)
endif()
add_test(NAME "install: tools and Python module run from a temporary prefix and the extracted DEB"
  COMMAND ${CMAKE_COMMAND}
    -DBINARY_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_BINARY_DIR}/install-run-test
    -DPYTHON_DIR=${SHAPETF_PYTHON_INSTALL_DIR}
    -DLIB_DIR=${CMAKE_INSTALL_LIBDIR}
    -DPACKAGE=${shapetf_package}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunInstalledTools.cmake)
set_tests_properties("install: tools and Python module run from a temporary prefix and the extracted DEB"
  PROPERTIES TIMEOUT 600)
# Stage 1 only and one of its longest: started first under ctest -j (tests/TestCosts.cmake).
set_tests_properties("install: tools and Python module run from a temporary prefix and the extracted DEB"
  PROPERTIES COST 60)
