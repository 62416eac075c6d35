#include "render/gl_renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

namespace vekta::render {

namespace {

constexpr const char* kVertexShader = R"(#version 120
varying vec3 v_pos;
varying vec3 v_normal;
varying float v_value;
void main() {
  vec4 p = gl_ModelViewMatrix * gl_Vertex;
  v_pos = p.xyz;
  v_normal = gl_NormalMatrix * gl_Normal;
  v_value = gl_MultiTexCoord0.x;
  gl_Position = gl_ProjectionMatrix * p;
}
)";

// Shading 0: Blinn-Phong, key light upper left and a weaker fill from the right (eye space).
// Shading 1: bright field; the transmitted fraction falls with the surface slope sin(theta)
//            = sqrt(1 - n_z^2), since steep membrane refracts light out of the objective.
// Shading 2: unlit.
constexpr const char* kFragmentShader = R"(#version 120
varying vec3 v_pos;
varying vec3 v_normal;
varying float v_value;
uniform int u_shading;
uniform int u_use_map;
uniform int u_ortho;
uniform vec3 u_base;
uniform float u_background;
uniform sampler1D u_map;
void main() {
  // Texel centres of the 256-entry table sit at (k + 0.5) / 256.
  vec3 c = u_use_map == 1
      ? texture1D(u_map, (0.5 + 255.0 * clamp(v_value, 0.0, 1.0)) / 256.0).rgb : u_base;
  // The surface is closed: back faces show only at silhouettes and keep the outward normal.
  vec3 n = normalize(v_normal);
  if (u_shading == 0) {
    vec3 v = u_ortho == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-v_pos);
    vec3 key = normalize(vec3(-0.45, 0.55, 0.70));
    vec3 fill = normalize(vec3(0.70, -0.25, 0.45));
    float diffuse = 0.72 * max(dot(n, key), 0.0) + 0.28 * max(dot(n, fill), 0.0);
    float spec = 0.28 * pow(max(dot(n, normalize(key + v)), 0.0), 48.0);
    gl_FragColor = vec4(c * (0.22 + diffuse) + vec3(spec), 1.0);
  } else if (u_shading == 1) {
    float s = sqrt(max(0.0, 1.0 - n.z * n.z));
    float transmitted = 0.88 - 0.62 * pow(s, 2.5);
    vec3 tint = u_use_map == 1 ? c : vec3(u_background);
    gl_FragColor = vec4(tint * transmitted, 1.0);
  } else {
    gl_FragColor = vec4(c, 1.0);
  }
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string log(4096, '\0');
    glGetShaderInfoLog(s, static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw RenderError("OpenGL shader does not compile: " + log);
  }
  return s;
}

GLuint link_program() {
  const GLuint p = glCreateProgram();
  glAttachShader(p, compile(GL_VERTEX_SHADER, kVertexShader));
  glAttachShader(p, compile(GL_FRAGMENT_SHADER, kFragmentShader));
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw RenderError("OpenGL shader program does not link");
  return p;
}

GLuint colormap_texture() {
  std::vector<float> rgb;
  for (const Color& c : viridis_table(256))
    rgb.insert(rgb.end(),
               {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)});
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_1D, tex);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB32F, 256, 0, GL_RGB, GL_FLOAT, rgb.data());
  return tex;
}

}  // namespace

struct GlRenderer::Context {
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> buffer;  // RGBA8, bottom row first, shape [H, W, 4]
  GLuint program = 0, texture = 0;
};

GlRenderer::GlRenderer(int width, int height, int supersample)
    : ctx_(std::make_unique<Context>()), width_(width), height_(height), ss_(supersample) {
  const int W = width * supersample, H = height * supersample;
  ctx_->osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx_->osmesa) throw RenderError("OSMesa: cannot create an off-screen GL context");
  ctx_->buffer.assign(4 * static_cast<size_t>(std::max(W, 1)) * static_cast<size_t>(std::max(H, 1)),
                      0);
  if (W < 1 || H < 1 ||
      !OSMesaMakeCurrent(ctx_->osmesa, ctx_->buffer.data(), GL_UNSIGNED_BYTE, W, H)) {
    OSMesaDestroyContext(ctx_->osmesa);
    throw RenderError("OSMesa: cannot bind a " + std::to_string(W) + " x " + std::to_string(H) +
                      " off-screen buffer");
  }
  try {
    ctx_->program = link_program();
    ctx_->texture = colormap_texture();
  } catch (...) {
    OSMesaDestroyContext(ctx_->osmesa);
    throw;
  }
}

GlRenderer::~GlRenderer() {
  OSMesaDestroyContext(ctx_->osmesa);
}

namespace {

void set_uniforms(GLuint program, const SurfaceStyle& style, bool ortho) {
  glUseProgram(program);
  glUniform1i(glGetUniformLocation(program, "u_shading"), static_cast<int>(style.shading));
  glUniform1i(glGetUniformLocation(program, "u_use_map"), style.use_colormap ? 1 : 0);
  glUniform1i(glGetUniformLocation(program, "u_ortho"), ortho ? 1 : 0);
  glUniform3f(glGetUniformLocation(program, "u_base"), static_cast<float>(style.base.r),
              static_cast<float>(style.base.g), static_cast<float>(style.base.b));
  glUniform1f(glGetUniformLocation(program, "u_background"),
              static_cast<float>(style.background_level));
  glUniform1i(glGetUniformLocation(program, "u_map"), 0);
}

}  // namespace

Raster GlRenderer::draw(const TriangleMesh& tri, const Camera& camera, const SurfaceStyle& style) {
  const int W = width_ * ss_, H = height_ * ss_;
  OSMesaMakeCurrent(ctx_->osmesa, ctx_->buffer.data(), GL_UNSIGNED_BYTE, W, H);
  glViewport(0, 0, W, H);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(camera.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(camera.view.data());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_1D, ctx_->texture);
  set_uniforms(ctx_->program, style, camera.orthographic);

  Eigen::VectorXd t(tri.value.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) t(k) = style.range.normalise(tri.value(k));
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glVertexPointer(3, GL_DOUBLE, 0, tri.position.data());
  glNormalPointer(GL_DOUBLE, 0, tri.normal.data());
  glTexCoordPointer(1, GL_DOUBLE, 0, t.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(tri.index.size()), GL_UNSIGNED_INT,
                 tri.index.data());
  glFinish();
  if (glGetError() != GL_NO_ERROR) throw RenderError("OpenGL reported an error while drawing");

  // Box-filter the supersampled buffer (bottom row first) into the raster (top row first).
  Raster r{width_, height_, std::vector<double>(4 * static_cast<size_t>(width_ * height_), 0.0)};
  const double norm = 1.0 / (255.0 * ss_ * ss_);
  for (int Y = 0; Y < H; ++Y)
    for (int X = 0; X < W; ++X) {
      const size_t src =
          4 * (static_cast<size_t>(Y) * static_cast<size_t>(W) + static_cast<size_t>(X));
      const size_t dst = r.offset(X / ss_, height_ - 1 - Y / ss_);
      for (size_t c = 0; c < 4; ++c) r.rgba[dst + c] += norm * ctx_->buffer[src + c];
    }
  return r;
}

Image composite(const Raster& raster, const Color& background) {
  Image img(raster.width, raster.height, background);
  for (int y = 0; y < raster.height; ++y)
    for (int x = 0; x < raster.width; ++x) {
      const size_t o = raster.offset(x, y);
      const double a = raster.rgba[o + 3];
      img.at(x, y) = {raster.rgba[o] + (1.0 - a) * background.r,
                      raster.rgba[o + 1] + (1.0 - a) * background.g,
                      raster.rgba[o + 2] + (1.0 - a) * background.b};
    }
  return img;
}

}  // namespace vekta::render
