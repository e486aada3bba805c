# cmake -P script (issue 14): the install runs from any prefix with nothing but the prefix itself.
# Installs into a temporary prefix, then runs the installed `shapetf --help` and `shapetf check`
# with LD_LIBRARY_PATH and PYTHONPATH cleared (RPATH $ORIGIN/../lib finds the library), the Python
# module from the prefix's own site folder (it finds the library through its _install.py), the
# pkg-config file; then, when PACKAGE is ON, makes the DEB with cpack, extracts it with
# dpkg-deb -x into a temporary root and runs the same from there.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run_checked what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}${err}")
  endif()
  set(run_out "${out}${err}" PARENT_SCOPE)
endfunction()

# Runs the installed tools and module below `root` (a prefix) with a clean environment.
function(check_tree root pysite libdir label)
  set(clean ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH --unset=PYTHONPATH --unset=SHAPETF_LIBRARY)
  run_checked("${label}: shapetf --help" ${clean} "${root}/bin/shapetf" --help)
  if(NOT run_out MATCHES "shapetf")
    message(FATAL_ERROR "${label}: shapetf --help printed no usage: ${run_out}")
  endif()
  run_checked("${label}: shapetf check" ${clean} "${root}/bin/shapetf" check "${root}/share/ShapeTF/iv/tf/cta_01.iv")
  execute_process(COMMAND ${clean} "PYTHONPATH=${root}/${pysite}" /usr/bin/python3 -c
      "import shapetf; lib = shapetf.load(); print('LIB', lib._name); r = shapetf.read_iv('${root}/share/ShapeTF/iv/tf/cta_01.iv'); r.ref(); print('NODE', shapetf.find(r, 'SoTFParams1D').getTypeId().getName().getString()); print('MODULE', shapetf.__file__)"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    if(NOT out MATCHES "LIB ${root}/${libdir}/libShapeTF.so.0" OR NOT out MATCHES "NODE SoTFParams1D"
       OR NOT out MATCHES "MODULE ${root}/${pysite}/shapetf/")
      message(FATAL_ERROR "${label}: the Python module did not use the installed module and library:\n${out}${err}")
    endif()
  elseif(err MATCHES "No module named 'pivy'")
    message("${label}: Python check skipped, Pivy not importable")
  else()
    message(FATAL_ERROR "${label}: Python import failed:\n${out}${err}")
  endif()
  message("${label}: tools and Python module run from ${root}")
endfunction()

run_checked("cmake --install" ${CMAKE_COMMAND} --install "${BINARY_DIR}" --prefix "${prefix}")
check_tree("${prefix}" "${PYTHON_DIR}" "${LIB_DIR}" "prefix")
find_program(pkgconfig pkg-config)
if(pkgconfig)
  run_checked("pkg-config" ${CMAKE_COMMAND} -E env "PKG_CONFIG_PATH=${prefix}/${LIB_DIR}/pkgconfig"
              ${pkgconfig} --cflags --libs shapetf)
  # The .pc file is relocatable (${pcfiledir}): its paths must lead into the moved prefix.
  if(NOT run_out MATCHES "-I([^ ]+) -L([^ ]+) -lShapeTF")
    message(FATAL_ERROR "pkg-config printed no -I/-L/-lShapeTF: ${run_out}")
  endif()
  get_filename_component(include_dir "${CMAKE_MATCH_1}" REALPATH)
  get_filename_component(lib_dir "${CMAKE_MATCH_2}" REALPATH)
  get_filename_component(want_prefix "${prefix}" REALPATH)
  if(NOT include_dir STREQUAL "${want_prefix}/include" OR NOT lib_dir STREQUAL "${want_prefix}/${LIB_DIR}")
    message(FATAL_ERROR "pkg-config gives the wrong paths for the moved prefix: ${run_out}")
  endif()
  message("pkg-config: ${run_out}")
endif()

if(PACKAGE)
  run_checked("cpack -G DEB" ${CMAKE_CPACK_COMMAND} -G DEB -B "${WORK_DIR}/package" --config "${BINARY_DIR}/CPackConfig.cmake")
  file(GLOB debs "${WORK_DIR}/package/*.deb")
  list(LENGTH debs n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "cpack made ${n} .deb files: ${debs}")
  endif()
  run_checked("dpkg-deb -I" dpkg-deb -I ${debs})
  if(NOT run_out MATCHES "Depends:[^\n]*libcoin80c" OR NOT run_out MATCHES "python3-pivy")
    message(FATAL_ERROR "the package does not depend on Coin and Pivy:\n${run_out}")
  endif()
  run_checked("dpkg-deb -x" dpkg-deb -x ${debs} "${WORK_DIR}/root")
  check_tree("${WORK_DIR}/root/usr" "${PYTHON_DIR}" "${LIB_DIR}" "package")
else()
  message("package: DEB check skipped, dpkg-deb was not found when the build was configured")
endif()
