cmake_minimum_required(VERSION 3.16...3.25)
project(ShapeTF VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Coin3D nodes for statistical transfer-function design in medical volume rendering")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

option(SHAPETF_BUILD_TESTS "Build the test suite" ON)
option(SHAPETF_BUILD_VIEWERS "Build the shapetf command and the shapetf-view application" ON)
option(SHAPETF_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(SHAPETF_BUILD_FUZZERS "Build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)
set(SHAPETF_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
if(SHAPETF_SANITIZE)
  # -fno-sanitize=vptr: Coin's API asks for casts of SoPath* to SoFullPath* (a subclass without
  # data of its own) to see inside nodekits, which the vptr check reports.
  add_compile_options(-fsanitize=${SHAPETF_SANITIZE} -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SHAPETF_SANITIZE})
endif()
if(SHAPETF_BUILD_FUZZERS)
  # The library and the harnesses share coverage instrumentation; libFuzzer's main is linked
  # into the harness executables only.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
set(SHAPETF_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the real CT volumes used by the data tests and benchmarks (tests skip when absent)")

include(GNUInstallDirs)
include(GenerateExportHeader)
include(CMakePackageConfigHelpers)
# Installed programs find the installed library next to them, in whatever prefix (issue 14).
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Coin REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
# Desktop GL for the volume renderer, EGL for offscreen contexts without an X display.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
# DICOM series (io/DicomReader.cpp), incl. JPEG 2000 and JPEG-LS decoding. Linked privately: no GDCM
# type appears in an installed header, so consumers need no GDCM.
set(GDCM_SKIP_USE_VTK ON)
find_package(GDCM REQUIRED)

# Headers are included as <ShapeTF/core/...>, <ShapeTF/nodes/...> both in the tree and installed:
# in the build tree a link ShapeTF -> source root makes the installed layout available.
set(SHAPETF_BUILD_INCLUDE "${CMAKE_BINARY_DIR}/include")
set(SHAPETF_GENERATED_INCLUDE "${CMAKE_BINARY_DIR}/generated")
file(MAKE_DIRECTORY "${SHAPETF_BUILD_INCLUDE}" "${SHAPETF_GENERATED_INCLUDE}/ShapeTF")
if(NOT EXISTS "${SHAPETF_BUILD_INCLUDE}/ShapeTF")
  file(CREATE_LINK "${CMAKE_SOURCE_DIR}" "${SHAPETF_BUILD_INCLUDE}/ShapeTF" SYMBOLIC)
endif()

# The public parts of the library, one folder each; every folder is installed with its headers.
set(SHAPETF_PUBLIC_DIRS core io elements nodes engines draggers render testing)
set(SHAPETF_SOURCES "")
foreach(dir IN LISTS SHAPETF_PUBLIC_DIRS)
  file(GLOB dir_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/${dir}/*.cpp")
  list(APPEND SHAPETF_SOURCES ${dir_sources})
endforeach()
# Internal modules: compiled in, headers not installed.
file(GLOB internal_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/internal/*.cpp")
list(APPEND SHAPETF_SOURCES ${internal_sources} "${CMAKE_SOURCE_DIR}/ShapeTF.cpp")

# Dragger geometry: each draggers/geometry/<Class>.iv becomes <Class>.ivh, a C++ raw string that the
# dragger's source includes as its compiled-in default (replaceable at run time, docs/editor.md).
set(SHAPETF_GEOMETRY_DIR "${CMAKE_BINARY_DIR}/generated/draggerGeometry")
file(GLOB dragger_geometry CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/draggers/geometry/*.iv")
foreach(iv IN LISTS dragger_geometry)
  get_filename_component(iv_name "${iv}" NAME_WE)
  set(ivh "${SHAPETF_GEOMETRY_DIR}/${iv_name}.ivh")
  add_custom_command(OUTPUT "${ivh}"
    COMMAND ${CMAKE_COMMAND} -DINPUT=${iv} -DOUTPUT=${ivh} -P "${CMAKE_SOURCE_DIR}/cmake/EmbedIv.cmake"
    DEPENDS "${iv}" "${CMAKE_SOURCE_DIR}/cmake/EmbedIv.cmake"
    COMMENT "Embedding dragger geometry ${iv_name}.iv" VERBATIM)
  list(APPEND SHAPETF_SOURCES "${ivh}")
endforeach()
# The tissue vocabulary of TF commands (iv/tissues.vocab), compiled in the same way as the
# built-in default of core/TissueVocabulary.cpp.
add_custom_command(OUTPUT "${SHAPETF_GEOMETRY_DIR}/tissues.vocab.h"
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_SOURCE_DIR}/iv/tissues.vocab -DOUTPUT=${SHAPETF_GEOMETRY_DIR}/tissues.vocab.h
          -P "${CMAKE_SOURCE_DIR}/cmake/EmbedIv.cmake"
  DEPENDS "${CMAKE_SOURCE_DIR}/iv/tissues.vocab" "${CMAKE_SOURCE_DIR}/cmake/EmbedIv.cmake"
  COMMENT "Embedding the tissue vocabulary" VERBATIM)
list(APPEND SHAPETF_SOURCES "${SHAPETF_GEOMETRY_DIR}/tissues.vocab.h")

add_library(ShapeTF SHARED ${SHAPETF_SOURCES})
# The LUT sampler runs on every TF edit; its inner loops are written to vectorize.
set_source_files_properties(core/LutSampler.cpp PROPERTIES COMPILE_OPTIONS "-O3")
# The 2D LUT sampler (issue 16) runs the same loops once per gradient row.
set_source_files_properties(core/LutSampler2D.cpp PROPERTIES COMPILE_OPTIONS "-O3")
# The CPU ray caster's sample loop is the frame time of machines without a GPU.
set_source_files_properties(core/RayCaster.cpp PROPERTIES COMPILE_OPTIONS "-O3")
set_source_files_properties(core/RayCasterTile.cpp PROPERTIES COMPILE_OPTIONS "-O3")
set_source_files_properties(core/RayCasterPackets.cpp PROPERTIES COMPILE_OPTIONS "-O3")
set_source_files_properties(core/RayCasterCubic.cpp PROPERTIES COMPILE_OPTIONS "-O3")
add_library(ShapeTF::ShapeTF ALIAS ShapeTF)
generate_export_header(ShapeTF BASE_NAME SHAPETF
  EXPORT_FILE_NAME "${SHAPETF_GENERATED_INCLUDE}/ShapeTF/ShapeTFExport.h")
set_target_properties(ShapeTF PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(ShapeTF PUBLIC
  "$<BUILD_INTERFACE:${SHAPETF_BUILD_INCLUDE}>"
  "$<BUILD_INTERFACE:${SHAPETF_GENERATED_INCLUDE}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_include_directories(ShapeTF PRIVATE "${SHAPETF_GEOMETRY_DIR}")
target_link_libraries(ShapeTF PUBLIC Coin::Coin PRIVATE Eigen3::Eigen ZLIB::ZLIB Threads::Threads gdcmMSFF
                      OpenGL::GL OpenGL::EGL)
target_include_directories(ShapeTF SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
# Preset files of 3D Slicer (XML) and ParaView (JSON), io/*PresetFile.cpp; linked privately.
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(ShapeTF PRIVATE tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
target_compile_options(ShapeTF PRIVATE -Wall -Wextra)
target_compile_definitions(ShapeTF PRIVATE
  SHAPETF_IV_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ShapeTF/iv")

if(SHAPETF_BUILD_VIEWERS)
  add_subdirectory(viewers)
endif()
if(SHAPETF_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Installation and the exported CMake package.
install(TARGETS ShapeTF EXPORT ShapeTFTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir IN LISTS SHAPETF_PUBLIC_DIRS)
  install(DIRECTORY "${dir}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/ShapeTF/${dir}"
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ShapeTF.h "${SHAPETF_GENERATED_INCLUDE}/ShapeTF/ShapeTFExport.h"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/ShapeTF")
install(DIRECTORY iv/ DESTINATION "${CMAKE_INSTALL_DATADIR}/ShapeTF/iv")
# The Python module (docs/python.md), in the site directory of the Python that has Pivy (Debian's
# /usr/bin/python3 unless Python3_EXECUTABLE says otherwise), relative to the prefix; or where
# SHAPETF_PYTHON_INSTALL_DIR says. A generated _install.py tells the module where the library is.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
set(shapetf_python_default "lib/python3/dist-packages")
if(Python3_Interpreter_FOUND)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import sys; print(sys.prefix)"
                  OUTPUT_VARIABLE shapetf_python_prefix OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(shapetf_python_prefix AND Python3_SITELIB)
    file(RELATIVE_PATH shapetf_python_default "${shapetf_python_prefix}" "${Python3_SITELIB}")
  endif()
endif()
set(SHAPETF_PYTHON_INSTALL_DIR "${shapetf_python_default}" CACHE STRING
    "Where the Python module goes, relative to the install prefix")
install(DIRECTORY python/shapetf DESTINATION "${SHAPETF_PYTHON_INSTALL_DIR}" PATTERN "__pycache__" EXCLUDE)
file(RELATIVE_PATH shapetf_python_to_lib "/${SHAPETF_PYTHON_INSTALL_DIR}/shapetf" "/${CMAKE_INSTALL_LIBDIR}")
configure_file(cmake/shapetf_install.py.in "${CMAKE_BINARY_DIR}/python/_install.py" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/python/_install.py" DESTINATION "${SHAPETF_PYTHON_INSTALL_DIR}/shapetf")
install(DIRECTORY draggers/geometry/ DESTINATION "${CMAKE_INSTALL_DATADIR}/ShapeTF/draggers")
install(EXPORT ShapeTFTargets NAMESPACE ShapeTF:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ShapeTF")
configure_package_config_file(cmake/ShapeTFConfig.cmake.in
  "${CMAKE_BINARY_DIR}/ShapeTFConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ShapeTF"
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/ShapeTFConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_BINARY_DIR}/ShapeTFConfig.cmake" "${CMAKE_BINARY_DIR}/ShapeTFConfigVersion.cmake"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ShapeTF")
# pkg-config, next to the CMake package (Coin has no .pc file on Debian: it is named in Libs).
file(RELATIVE_PATH shapetf_pc_to_prefix "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" shapetf_pc_to_prefix "${shapetf_pc_to_prefix}")
configure_file(cmake/shapetf.pc.in "${CMAKE_BINARY_DIR}/shapetf.pc" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/shapetf.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")

# After the install rules: the install tests read their variables (SHAPETF_PYTHON_INSTALL_DIR)
# at configure time, and a first configure of a fresh clone has no cache to fall back on.
if(SHAPETF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# A Debian package of the install: `cpack -G DEB` in the build folder (docs/getting-started.md).
include(cmake/ShapeTFPackaging.cmake)
include(cmake/ShapeTFDocs.cmake)
