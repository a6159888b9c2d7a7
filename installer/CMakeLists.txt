# Debian package: cpack -G DEB from the build directory. Variables first, include(CPack) last.
set(CPACK_PACKAGE_NAME "swarmstation")
set(CPACK_PACKAGE_VENDOR "SwarmStation developers")
set(CPACK_PACKAGE_CONTACT "SwarmStation developers <dev@swarmstation.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Only recommended by libqt6gui6, but the GUI cannot start without a platform plugin.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
include(CPack)
