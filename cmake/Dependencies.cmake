# Every dependency is a Debian 12 package; a missing one stops configuration
# with the package to install.
find_package(PkgConfig QUIET)

macro(glim_require_header var header package)
  find_path(${var} NAMES ${header})
  if(NOT ${var})
    message(FATAL_ERROR "glim needs ${header}: install the Debian package '${package}' (apt-get install ${package})")
  endif()
endmacro()

find_package(Boost 1.74 QUIET)
if(NOT Boost_FOUND)
  message(FATAL_ERROR "glim needs Boost.Spirit X3: install the Debian package 'libboost-dev'")
endif()
glim_require_header(GLM_INCLUDE_DIR glm/glm.hpp libglm-dev)
glim_require_header(STB_INCLUDE_DIR stb/stb_image_write.h libstb-dev)
glim_require_header(TINYGLTF_INCLUDE_DIR tiny_gltf.h libtinygltf-dev)

find_package(Threads REQUIRED)

add_library(glim_deps INTERFACE)
target_include_directories(glim_deps SYSTEM INTERFACE ${Boost_INCLUDE_DIRS} ${GLM_INCLUDE_DIR} ${STB_INCLUDE_DIR})

if(BUILD_TESTING)
  glim_require_header(CATCH2_INCLUDE_DIR catch2/catch.hpp catch2)
  find_package(Catch2 2 CONFIG REQUIRED)  # for catch_discover_tests
  if(NOT PKG_CONFIG_FOUND)
    message(FATAL_ERROR "glim's tests need pkg-config: install the Debian package 'pkg-config'")
  endif()
  pkg_check_modules(OSMESA osmesa)
  if(NOT OSMESA_FOUND)
    message(FATAL_ERROR "glim's tests compare against Mesa: install the Debian package 'libosmesa6-dev'")
  endif()
  glim_require_header(GLUT_INCLUDE_DIR GL/glut.h libglut-dev)
  pkg_check_modules(GLU glu)
  if(NOT GLU_FOUND)
    message(FATAL_ERROR "glim's tests compare against libGLU: install the Debian package 'libglu1-mesa-dev'")
  endif()
endif()
