#include "gl/gl_sink_adapter.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace glim::gl {

void GlContextSink::mult_matrix(const double m[16]) {
    // glMultMatrixd: GL keeps float matrices, so the doubles round to float (as Mesa does).
    float f[16];
    for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(m[i]);
    keep(gl_.mult_matrix(glm::make_mat4(f)));
}

void GlContextSink::mult_matrix_f(const float m[16]) { keep(gl_.mult_matrix(glm::make_mat4(m))); }

void GlContextSink::translate(double x, double y, double z) {
    keep(gl_.translate(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
}

}  // namespace glim::gl
