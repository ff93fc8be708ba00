// Test helper: evaluates a fragment shader over a Size x Size grid of pixels into a 32-bit float
// target, through the headless EGL window, and reads the values back. The shader gets one
// triangle covering the viewport; it writes `out vec4 colour` from gl_FragCoord.
#ifndef ShadeKitGPUGrid_h
#define ShadeKitGPUGrid_h

#include "vtkNew.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtk_glew.h"

#include <functional>
#include <string>
#include <vector>

class ShadeKitGPUGrid
{
public:
  explicit ShadeKitGPUGrid(int size)
    : Size(size)
  {
    if (!this->Window->EnsureContext())
    {
      this->Error = this->Window->GetContextAttempts();
      return;
    }
    this->Window->MakeCurrent();
    this->Vertex =
      this->Compile(GL_VERTEX_SHADER,
                    "#version 150\nvoid main() { vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID & 2) * 2 - 1);"
                    " gl_Position = vec4(p, 0.0, 1.0); }\n");
    glGenTextures(1, &this->Texture);
    glBindTexture(GL_TEXTURE_2D, this->Texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, size, size, 0, GL_RGBA, GL_FLOAT, nullptr);
    glGenFramebuffers(1, &this->Framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, this->Framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, this->Texture, 0);
    glGenVertexArrays(1, &this->VertexArray);
  }

  ~ShadeKitGPUGrid()
  {
    if (this->Error.empty())
    {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glDeleteFramebuffers(1, &this->Framebuffer);
      glDeleteTextures(1, &this->Texture);
      glDeleteVertexArrays(1, &this->VertexArray);
      glDeleteShader(this->Vertex);
    }
  }

  bool Ready() const { return this->Error.empty() && this->Vertex != 0; }
  const std::string& GetError() const { return this->Error; }

  /**
   * Compiles `fragmentSource`, calls `setUniforms(program)`, draws, and returns Size*Size*4
   * floats (bottom row first). Empty, with GetError() set, if the shader does not compile.
   */
  std::vector<float> Run(
    const std::string& fragmentSource, const std::function<void(GLuint)>& setUniforms = [](GLuint) {})
  {
    std::vector<float> pixels;
    const GLuint fragment = this->Compile(GL_FRAGMENT_SHADER, fragmentSource);
    if (!fragment)
    {
      return pixels;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, this->Vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    glUseProgram(program);
    setUniforms(program);
    glBindFramebuffer(GL_FRAMEBUFFER, this->Framebuffer);
    glBindVertexArray(this->VertexArray);
    glViewport(0, 0, this->Size, this->Size);
    // Whatever state VTK left: nothing may stop or alter the one triangle.
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(-1, -1, -1, -1); // a pixel the triangle misses reads -1
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    pixels.resize(static_cast<size_t>(this->Size) * this->Size * 4);
    glReadPixels(0, 0, this->Size, this->Size, GL_RGBA, GL_FLOAT, pixels.data());
    if (glGetError() != GL_NO_ERROR)
    {
      this->Error = "OpenGL error while drawing";
      pixels.clear();
    }
    glDeleteProgram(program);
    glDeleteShader(fragment);
    return pixels;
  }

private:
  GLuint Compile(GLenum type, const std::string& source)
  {
    GLuint shader = glCreateShader(type);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok)
    {
      char buffer[8192];
      glGetShaderInfoLog(shader, sizeof(buffer), nullptr, buffer);
      this->Error = buffer;
      glDeleteShader(shader);
      return 0;
    }
    return shader;
  }

  int Size;
  std::string Error;
  vtkNew<vtkShadeKitEGLRenderWindow> Window;
  GLuint Vertex = 0, Texture = 0, Framebuffer = 0, VertexArray = 0;
};

#endif
