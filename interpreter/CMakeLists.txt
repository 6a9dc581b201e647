# interpreter library. The GL state machine is glim_glcontext (gl_context.cmake,
# the lead's); glim_interp must link it rather than compile gl_context.cpp again.
include(${CMAKE_CURRENT_LIST_DIR}/gl_context.cmake)
include(geometry.cmake)
