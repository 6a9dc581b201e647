# The Debian package: `cpack -G DEB` in the build directory makes glim_<version>_<arch>.deb
# from the install rules of cmake/Install.cmake, installed under /usr.
set(GLIM_PACKAGE_MAINTAINER "glim maintainers <glim-maintainers@example.org>" CACHE STRING
  "The Maintainer field of the Debian package: whoever builds and hands it out")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME glim)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${GLIM_PACKAGE_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "renders OpenGL 1.x scene scripts to PNG images")
set(CPACK_PACKAGE_DESCRIPTION "\
glim interprets scene scripts written as OpenGL 1.x programs (a documented
subset of C99 calling GL, GLU and GLUT, as lecture and textbook code does),
runs the GL 1.x fixed-function state machine and draws the result with its
own software scanline renderer into a PNG image. No display, GPU or OpenGL
library is needed.

Made for teaching shading: flat, Gouraud and per-pixel Phong side by side,
each lighting term alone, wireframes, a pixel's lighting equation term by
term, and compiler-quality error messages. Also writes what a script draws
as glTF 2.0. The package holds the glim command, its manual page, bash and
zsh completion, the lecture's example scenes and the documentation.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # glim_0.1.0_amd64.deb, as apt and dpkg name packages
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${GLIM_PACKAGE_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends comes from the shared libraries the binary links (dpkg-shlibdeps, in dpkg-dev).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "bash-completion")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

# `make package_source` must not sweep build trees and the git directory into the tarball.
set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build[^/]*/")

include(CPack)
