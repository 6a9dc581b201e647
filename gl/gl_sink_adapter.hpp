// geometry::GlSink onto GlContext: lets the GLU and GLUT geometry (which emits GL calls
// through geometry::GlSink) draw into the state machine. The first GL error is kept for
// the builtin that ran the geometry to report at its call.
#pragma once

#include "gl/gl_context.hpp"
#include "geometry/gl_sink.hpp"

namespace glim::gl {

class GlContextSink final : public geometry::GlSink {
  public:
    explicit GlContextSink(GlContext& gl) : gl_(gl) {}

    void begin(GLenum mode) override { keep(gl_.begin(mode)); }
    void end() override { keep(gl_.end()); }
    void normal(float x, float y, float z) override { keep(gl_.normal(x, y, z)); }
    void tex_coord(float s, float t) override { keep(gl_.tex_coord(s, t, 0.0f, 1.0f)); }
    void vertex(float x, float y, float z) override { keep(gl_.vertex(x, y, z, 1.0f)); }
    void mult_matrix(const double m[16]) override;
    void mult_matrix_f(const float m[16]) override;
    void translate(double x, double y, double z) override;
    void ortho(double l, double r, double b, double t, double n, double f) override { keep(gl_.ortho(l, r, b, t, n, f)); }

    /// The first error any forwarded call raised (gl_ok if none).
    const GlStatus& status() const { return first_; }

  private:
    void keep(const GlStatus& s) {
        if (!s && first_) first_ = s;
    }
    GlContext& gl_;
    GlStatus first_{};
};

}  // namespace glim::gl
