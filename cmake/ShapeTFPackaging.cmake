# CPack: `cpack -G DEB` in the build folder makes shapetf_<version>_<arch>.deb of the install
# (library, tools, headers, CMake and pkg-config files, the iv/ files, the Python module), for
# Debian 12. Run-time dependencies are found by dpkg-shlibdeps; the ones Coin and the module load
# at run time by name (dlopen, Python import) are listed here.
set(CPACK_PACKAGE_NAME "shapetf")
set(CPACK_PACKAGE_VENDOR "ShapeTF")
set(CPACK_PACKAGE_CONTACT "ShapeTF maintainers <shapetf@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Without debug information: a tenth of the size, and packing takes seconds instead of minutes.
set(CPACK_STRIP_FILES ON)
# Coin dlopen()s these by their unversioned names (docs/getting-started.md); Pivy for the module.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libsimage-dev, libglu1-mesa-dev, zlib1g-dev, libfreetype-dev, libfontconfig-dev, python3-pivy")
set(CPACK_GENERATOR "DEB")
include(CPack)
