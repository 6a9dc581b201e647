# glTF 2.0 in and out (glTF engineer). tinygltf is Debian's libtinygltf-dev:
# its header declares, and libtinygltf.so (built with its JSON parser and
# stb_image inside) implements, so no file here defines TINYGLTF_IMPLEMENTATION.
find_package(TinyGLTF CONFIG QUIET)
if(NOT TinyGLTF_FOUND)
  message(FATAL_ERROR "glim needs tinygltf: install the Debian package 'libtinygltf-dev'")
endif()

add_library(glim_gltf STATIC
  gltf_json.cpp
  gltf_load.cpp
  gltf_materials.cpp
  gltf_draw.cpp
  gltf_framing.cpp
  gltf_export.cpp
)
target_include_directories(glim_gltf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_gltf PUBLIC glim_gl glim_deps PRIVATE TinyGLTF::TinyGLTF)
target_compile_options(glim_gltf PRIVATE ${GLIM_WARNINGS})
