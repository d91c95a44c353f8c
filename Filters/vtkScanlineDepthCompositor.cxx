#include "vtkScanlineDepthCompositor.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkScanlineDepthCompositor);

namespace
{
// Fragment shader body. The texture holds (intensity, window depth) per image pixel; a negative
// depth marks an uncovered pixel. The quad covers exactly the viewport, so texCoord * size is the
// pixel's position in the image (at the pixel centre, i + 0.5): floor() gives the texel index
// independently of where the viewport sits in the framebuffer.
const char* CompositorFSDecl = "uniform sampler2D texelData;\n"
                               "uniform ivec2 imageSize;\n"
                               "uniform int encodedIds;\n";

const char* CompositorFSImpl =
  "  ivec2 ij = clamp(ivec2(floor(texCoord * vec2(imageSize))), ivec2(0), imageSize - 1);\n"
  "  vec2 texel = texelFetch(texelData, ij, 0).rg;\n"
  "  if (texel.g < 0.0)\n"
  "  {\n"
  "    discard;\n"
  "  }\n"
  "  if (encodedIds != 0)\n"
  "  {\n"
  // An integer below 2^24, exact in float: its three bytes as vtkHardwareSelector reads them
  // back (red the lowest). Divisions by powers of two and floor are exact here.
  "    float v = texel.r;\n"
  "    float b = floor(v / 65536.0);\n"
  "    float g = floor((v - b * 65536.0) / 256.0);\n"
  "    float r = v - b * 65536.0 - g * 256.0;\n"
  "    gl_FragData[0] = vec4(r / 255.0, g / 255.0, b / 255.0, 1.0);\n"
  "  }\n"
  "  else\n"
  "  {\n"
  "    gl_FragData[0] = vec4(texel.r, texel.r, texel.r, 1.0);\n"
  "  }\n"
  "  gl_FragDepth = texel.g;\n";

// Typed, single-component point-data array of the image, or nullptr.
template <class ArrayT>
ArrayT* GetScalarArray(vtkImageData* image, const char* name, vtkIdType count)
{
  ArrayT* array = ArrayT::SafeDownCast(image->GetPointData()->GetAbstractArray(name));
  if (!array || array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != count)
  {
    return nullptr;
  }
  return array;
}
} // namespace

//------------------------------------------------------------------------------
vtkScanlineDepthCompositor::vtkScanlineDepthCompositor() = default;

//------------------------------------------------------------------------------
vtkScanlineDepthCompositor::~vtkScanlineDepthCompositor()
{
  // The GL objects must be freed with their context current; the owning mapper is expected to
  // have called ReleaseGraphicsResources(). The quad helper frees itself through its resource
  // callback if the window is still alive.
  this->QuadHelper.reset();
}

//------------------------------------------------------------------------------
double vtkScanlineDepthCompositor::ComputeWindowDepth(
  double distance, const double zNdcCoefficients[4])
{
  const double zEye = -distance;
  const double zClip = zNdcCoefficients[0] * zEye + zNdcCoefficients[1];
  const double wClip = zNdcCoefficients[2] * zEye + zNdcCoefficients[3];
  const double windowDepth = 0.5 * (zClip / wClip) + 0.5;
  if (!std::isfinite(windowDepth))
  {
    return 1.0; // +inf distance (perspective gives inf/inf): the far plane
  }
  return std::min(1.0, std::max(0.0, windowDepth));
}

//------------------------------------------------------------------------------
void vtkScanlineDepthCompositor::Draw(
  vtkRenderer* renderer, vtkImageData* image, double zNdcCoefficients[4])
{
  if (!renderer || !image || !zNdcCoefficients)
  {
    vtkErrorMacro("Draw needs a renderer, an image and the projection coefficients.");
    return;
  }
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro("The renderer is not attached to a vtkOpenGLRenderWindow.");
    return;
  }

  int dims[3];
  image->GetDimensions(dims);
  const float* intensity = nullptr;
  const float* depth = nullptr;
  const unsigned char* mask = nullptr;
  if (!this->ValidateImage(image, dims[0], dims[1], intensity, depth, mask))
  {
    return;
  }

  // Resources created for another window cannot be used in this one.
  if (this->Context && this->Context != renWin)
  {
    this->ReleaseGraphicsResources(this->Context);
  }
  this->Context = renWin;

  int width, height, x0, y0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  if (width <= 0 || height <= 0)
  {
    return;
  }
  if (width != dims[0] || height != dims[1])
  {
    vtkWarningMacro("Image is " << dims[0] << "x" << dims[1] << " but the viewport is " << width
                                << "x" << height << "; drawing it scaled (nearest pixel).");
  }

  this->PackTexels(dims[0] * dims[1], intensity, depth, mask, zNdcCoefficients);
  if (!this->UploadTexture(renWin, dims[0], dims[1]) || !this->ReadyProgram(renWin))
  {
    return;
  }
  this->RenderQuad(renWin, renderer, dims[0], dims[1]);
}

//------------------------------------------------------------------------------
bool vtkScanlineDepthCompositor::ValidateImage(vtkImageData* image, int width, int height,
  const float*& intensity, const float*& depth, const unsigned char*& mask)
{
  int dims[3];
  image->GetDimensions(dims);
  if (width <= 0 || height <= 0 || dims[2] != 1)
  {
    vtkErrorMacro("Image must be a non-empty 2D image (W x H x 1).");
    return false;
  }
  const vtkIdType count = static_cast<vtkIdType>(width) * height;
  auto* intensityArray = GetScalarArray<vtkFloatArray>(image, "Intensity", count);
  auto* depthArray = GetScalarArray<vtkFloatArray>(image, "Depth", count);
  auto* maskArray = GetScalarArray<vtkUnsignedCharArray>(image, "Mask", count);
  if (!intensityArray || !depthArray || !maskArray)
  {
    vtkErrorMacro("Image needs one-component point arrays Intensity (float), Depth (float) and "
                  "Mask (unsigned char) with one value per pixel.");
    return false;
  }
  intensity = intensityArray->GetPointer(0);
  depth = depthArray->GetPointer(0);
  mask = maskArray->GetPointer(0);
  return true;
}

//------------------------------------------------------------------------------
void vtkScanlineDepthCompositor::PackTexels(int count, const float* intensity, const float* depth,
  const unsigned char* mask, const double zNdcCoefficients[4])
{
  this->TexelData.resize(2 * static_cast<size_t>(count));
  float* texel = this->TexelData.data();
  for (int i = 0; i < count; ++i, texel += 2)
  {
    if (mask[i])
    {
      texel[0] = intensity[i];
      texel[1] = static_cast<float>(ComputeWindowDepth(depth[i], zNdcCoefficients));
    }
    else
    {
      texel[0] = 0.0f;
      texel[1] = -1.0f; // discarded by the shader
    }
  }
}

//------------------------------------------------------------------------------
bool vtkScanlineDepthCompositor::UploadTexture(vtkOpenGLRenderWindow* renWin, int width, int height)
{
  vtkOpenGLState::ScopedglActiveTexture activeTextureSaver(renWin->GetState());
  vtkTextureObject* texture = this->Texture;
  texture->SetContext(renWin);
  if (texture->GetHandle() == 0)
  {
    // First use (or after ReleaseGraphicsResources): set the format and sampling once.
    texture->SetInternalFormat(GL_RG32F);
    texture->SetFormat(GL_RG);
    texture->SetDataType(GL_FLOAT);
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
  }
  // The texture object and its GL name are kept from frame to frame; Create2DFromRaw only
  // re-specifies the level-0 image (glTexImage2D). This keeps the class free of direct GL calls,
  // so the module needs no link to the OpenGL library beyond VTK::RenderingOpenGL2.
  if (!texture->Create2DFromRaw(static_cast<unsigned int>(width), static_cast<unsigned int>(height),
        2, VTK_FLOAT, this->TexelData.data()))
  {
    vtkErrorMacro("Could not create the " << width << "x" << height << " RG32F texture.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkScanlineDepthCompositor::ReadyProgram(vtkOpenGLRenderWindow* renWin)
{
  if (!this->QuadHelper)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Decl", CompositorFSDecl);
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl", CompositorFSImpl);
    this->QuadHelper.reset(new vtkOpenGLQuadHelper(
      renWin, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
  }
  else
  {
    renWin->GetShaderCache()->ReadyShaderProgram(this->QuadHelper->Program);
  }
  if (!this->QuadHelper->Program || !this->QuadHelper->Program->GetCompiled())
  {
    vtkErrorMacro("Could not compile the depth compositing shader.");
    this->QuadHelper.reset();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkScanlineDepthCompositor::RenderQuad(
  vtkOpenGLRenderWindow* renWin, vtkRenderer* renderer, int imageWidth, int imageHeight)
{
  vtkOpenGLState* ostate = renWin->GetState();
  // Everything changed below is restored when these go out of scope.
  vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  vtkOpenGLState::ScopedglActiveTexture activeTextureSaver(ostate);

  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  ostate->vtkglDepthMask(this->DepthWrites ? GL_TRUE : GL_FALSE);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);

  // The quad spans NDC [-1, 1]^2, so it covers the current viewport: the one the other actors'
  // geometry is being drawn with. During RenderPiece that is the renderer's tiled viewport in the
  // window, or (origin 0,0) the framebuffer object of a render pass drawing the renderer
  // offscreen; forcing GetTiledSizeAndOrigin's origin there would misplace the image. Only if no
  // usable viewport is set, fall back to the renderer's tiled viewport.
  int viewport[4];
  ostate->vtkglGetIntegerv(GL_VIEWPORT, viewport);
  if (viewport[2] <= 0 || viewport[3] <= 0)
  {
    int w, h, x0, y0;
    renderer->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
    ostate->vtkglViewport(x0, y0, w, h);
  }
  else if (viewport[2] != imageWidth || viewport[3] != imageHeight)
  {
    vtkDebugMacro("Viewport is " << viewport[2] << "x" << viewport[3] << ", image " << imageWidth
                                 << "x" << imageHeight << ": the image is scaled (nearest pixel).");
  }

  vtkShaderProgram* program = this->QuadHelper->Program;
  this->Texture->Activate();
  program->SetUniformi("texelData", this->Texture->GetTextureUnit());
  const int imageSize[2] = { imageWidth, imageHeight };
  program->SetUniform2i("imageSize", imageSize);
  program->SetUniformi("encodedIds", this->EncodedIds ? 1 : 0);
  this->QuadHelper->Render();
  this->Texture->Deactivate();
}

//------------------------------------------------------------------------------
void vtkScanlineDepthCompositor::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->QuadHelper)
  {
    this->QuadHelper->ReleaseGraphicsResources(window);
    this->QuadHelper.reset();
  }
  this->Texture->ReleaseGraphicsResources(window);
  this->TexelData.clear();
  this->TexelData.shrink_to_fit();
}

//------------------------------------------------------------------------------
void vtkScanlineDepthCompositor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Context: " << static_cast<void*>(this->Context.GetPointer()) << "\n";
  os << indent << "Texture: " << this->Texture->GetWidth() << "x" << this->Texture->GetHeight()
     << " (handle " << this->Texture->GetHandle() << ")\n";
  os << indent << "EncodedIds: " << this->EncodedIds << "\n";
  os << indent << "DepthWrites: " << this->DepthWrites << "\n";
  os << indent << "QuadHelper: " << (this->QuadHelper ? "created" : "none") << "\n";
}
