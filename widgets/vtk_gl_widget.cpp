#include "widgets/vtk_gl_widget.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QOpenGLWindow>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace bath {

// The native child window VTK draws into. Its context is Qt's; VTK is told it does not own it.
class VtkGLWindow final : public QOpenGLWindow {
 public:
  explicit VtkGLWindow(VtkGLWidget* host);
  ~VtkGLWindow() override;

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor;
  vtkSmartPointer<vtkRenderer> renderer;
  bool gl_usable = false;
  std::uint64_t frames_drawn = 0;

  // Draws the view now into an offscreen framebuffer and reads it back.
  QImage grab();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void forwardMouse(QMouseEvent* event, unsigned long vtk_event);
  void draw(unsigned int target_framebuffer);

  VtkGLWidget* host_;
};

VtkGLWindow::VtkGLWindow(VtkGLWidget* host) : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate), host_(host) {
  QSurfaceFormat fmt = format();
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setDepthBufferSize(24);
  fmt.setStencilBufferSize(0);
  fmt.setSamples(0);
  // Never wait for the display's refresh in a swap: the GUI thread also polls the camera and
  // feeds the engine's screen watchdog.
  fmt.setSwapInterval(0);
  setFormat(fmt);

  window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  renderer = vtkSmartPointer<vtkRenderer>::New();
  window->AddRenderer(renderer);
  window->SetOwnContext(false);
  window->SetFrameBlitModeToNoBlit();
  window->SetReadyForRendering(false);
  window->SetMultiSamples(0);

  // VTK asks the host to make its context current; it must be the raw context call
  // (QOpenGLContext::makeCurrent on this window's surface), as QOpenGLWidget::makeCurrent() would
  // also rebind a framebuffer object behind VTK's state cache.
  auto make_current = vtkSmartPointer<vtkCallbackCommand>::New();
  make_current->SetClientData(this);
  make_current->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* self = static_cast<VtkGLWindow*>(client);
    QOpenGLContext* ctx = self->context();
    if (ctx && QOpenGLContext::currentContext() != ctx) ctx->makeCurrent(self);
  });
  window->AddObserver(vtkCommand::WindowMakeCurrentEvent, make_current);

  auto is_current = vtkSmartPointer<vtkCallbackCommand>::New();
  is_current->SetClientData(this);
  is_current->SetCallback([](vtkObject*, unsigned long, void* client, void* call_data) {
    auto* self = static_cast<VtkGLWindow*>(client);
    *static_cast<bool*>(call_data) = self->context() && QOpenGLContext::currentContext() == self->context();
  });
  window->AddObserver(vtkCommand::WindowIsCurrentEvent, is_current);

  auto supports = vtkSmartPointer<vtkCallbackCommand>::New();
  supports->SetCallback([](vtkObject*, unsigned long, void*, void* call_data) {
    *static_cast<int*>(call_data) = 1;
  });
  window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, supports);

  interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor->SetRenderWindow(window);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor->SetInteractorStyle(style);
  // Renders requested by the interactor become Qt update requests, so VTK only draws in paintGL().
  interactor->EnableRenderOff();
  auto render_request = vtkSmartPointer<vtkCallbackCommand>::New();
  render_request->SetClientData(this);
  render_request->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<VtkGLWindow*>(client)->update();
  });
  interactor->AddObserver(vtkCommand::RenderEvent, render_request);
  interactor->Enable();
}

VtkGLWindow::~VtkGLWindow() {
  if (gl_usable && context()) {
    makeCurrent();
    window->Finalize();
    doneCurrent();
  }
}

void VtkGLWindow::initializeGL() {
  const QSurfaceFormat fmt = context()->format();
  const bool new_enough = fmt.majorVersion() > 3 || (fmt.majorVersion() == 3 && fmt.minorVersion() >= 2);
  if (!context()->isValid() || !new_enough) {
    emit host_->glUnavailable(VtkGLWidget::tr("The 3-D view needs OpenGL 3.2; this display offers %1.%2.")
                                  .arg(fmt.majorVersion())
                                  .arg(fmt.minorVersion()));
    return;
  }
  window->SetIsCurrent(true);
  window->OpenGLInitContext();
  gl_usable = true;
}

void VtkGLWindow::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatio();
  const int pw = static_cast<int>(w * dpr);
  const int ph = static_cast<int>(h * dpr);
  window->SetSize(pw, ph);
  interactor->SetSize(pw, ph);
}

void VtkGLWindow::paintGL() { draw(defaultFramebufferObject()); }

QImage VtkGLWindow::grab() {
  if (!gl_usable || !context()) return {};
  makeCurrent();
  const QSize pixels = size() * devicePixelRatio();
  if (pixels.isEmpty()) return {};
  QOpenGLFramebufferObject target(pixels);
  draw(target.handle());
  QImage image = target.toImage();
  image.setDevicePixelRatio(devicePixelRatio());
  return image;
}

void VtkGLWindow::draw(unsigned int target_framebuffer) {
  if (!gl_usable) {
    context()->functions()->glClearColor(0.12f, 0.13f, 0.15f, 1.0f);
    context()->functions()->glClear(GL_COLOR_BUFFER_BIT);
    return;
  }
  ++frames_drawn;
  vtkOpenGLState* state = window->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);  // Qt leaves GL_LESS; VTK expects GL_LEQUAL
  window->SetReadyForRendering(true);
  window->Render();
  window->SetReadyForRendering(false);
  state->Pop();

  // Copy VTK's display framebuffer into the target (the window's back buffer, or grab()'s).
  const int w = window->GetSize()[0];
  const int h = window->GetSize()[1];
  state->PushDrawFramebufferBinding();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, target_framebuffer);
  window->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopDrawFramebufferBinding();
}

void VtkGLWindow::forwardMouse(QMouseEvent* event, unsigned long vtk_event) {
  const qreal dpr = devicePixelRatio();
  const QPointF p = event->position() * dpr;
  interactor->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()),
                                       (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                       (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  interactor->InvokeEvent(vtk_event, event);
}

void VtkGLWindow::mousePressEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
}

void VtkGLWindow::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonReleaseEvent); break;
    default: break;
  }
}

void VtkGLWindow::mouseMoveEvent(QMouseEvent* event) {
  if (event->buttons() != Qt::NoButton) forwardMouse(event, vtkCommand::MouseMoveEvent);
}

void VtkGLWindow::wheelEvent(QWheelEvent* event) {
  const qreal dpr = devicePixelRatio();
  const QPointF p = event->position() * dpr;
  interactor->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()));
  const int delta = event->angleDelta().y();
  if (delta > 0) interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  if (delta < 0) interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  event->accept();
}

VtkGLWidget::VtkGLWidget(QWidget* parent) : QWidget(parent) {
  window_ = new VtkGLWindow(this);
  container_ = QWidget::createWindowContainer(window_, this);
  container_->setObjectName(QStringLiteral("cloudViewGLContainer"));
  container_->setFocusPolicy(Qt::ClickFocus);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(container_);
}

VtkGLWidget::~VtkGLWidget() = default;

vtkRenderer* VtkGLWidget::renderer() const { return window_->renderer; }
vtkGenericOpenGLRenderWindow* VtkGLWidget::renderWindow() const { return window_->window; }
bool VtkGLWidget::glUsable() const { return window_->gl_usable; }
std::uint64_t VtkGLWidget::framesDrawn() const { return window_->frames_drawn; }
void VtkGLWidget::requestRender() { window_->update(); }
QImage VtkGLWidget::grabFramebuffer() { return window_->grab(); }
QWindow* VtkGLWidget::glWindow() const { return window_; }

}  // namespace bath
