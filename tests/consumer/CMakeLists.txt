# Installs ShapeTF into a temporary prefix and builds a tiny outside Coin program against it
# with find_package(ShapeTF CONFIG REQUIRED), then runs it.
add_test(NAME "install: outside consumer builds and runs against an installed ShapeTF"
  COMMAND ${CMAKE_COMMAND}
    -DBINARY_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DWORK_DIR=${CMAKE_BINARY_DIR}/consumer-test
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunConsumer.cmake)
set_tests_properties("install: outside consumer builds and runs against an installed ShapeTF" PROPERTIES TIMEOUT 600)
