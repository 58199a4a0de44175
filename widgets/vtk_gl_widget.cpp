#include "widgets/vtk_gl_widget.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

namespace bath {

VtkGLWidget::VtkGLWidget(QWidget* parent) : QOpenGLWidget(parent) {
  QSurfaceFormat fmt = format();
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setDepthBufferSize(24);
  fmt.setStencilBufferSize(0);
  fmt.setSamples(0);
  setFormat(fmt);
  setMouseTracking(false);
  setFocusPolicy(Qt::ClickFocus);

  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  window_->AddRenderer(renderer_);
  window_->SetOwnContext(false);
  window_->SetFrameBlitModeToNoBlit();
  window_->SetReadyForRendering(false);
  window_->SetMultiSamples(0);

  // VTK asks the host to make its context current; it must be the raw context call: the widget's
  // makeCurrent() would also rebind its FBO behind VTK's state cache.
  auto make_current = vtkSmartPointer<vtkCallbackCommand>::New();
  make_current->SetClientData(this);
  make_current->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* self = static_cast<VtkGLWidget*>(client);
    QOpenGLContext* ctx = self->context();
    if (ctx && self->surface_ && QOpenGLContext::currentContext() != ctx) ctx->makeCurrent(self->surface_);
  });
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, make_current);

  auto is_current = vtkSmartPointer<vtkCallbackCommand>::New();
  is_current->SetClientData(this);
  is_current->SetCallback([](vtkObject*, unsigned long, void* client, void* call_data) {
    auto* self = static_cast<VtkGLWidget*>(client);
    *static_cast<bool*>(call_data) = self->context() && QOpenGLContext::currentContext() == self->context();
  });
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, is_current);

  auto supports = vtkSmartPointer<vtkCallbackCommand>::New();
  supports->SetCallback([](vtkObject*, unsigned long, void*, void* call_data) {
    *static_cast<int*>(call_data) = 1;
  });
  window_->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, supports);

  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(window_);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);
  // Renders requested by the interactor become Qt repaints, so VTK only draws inside paintGL().
  interactor_->EnableRenderOff();
  auto render_request = vtkSmartPointer<vtkCallbackCommand>::New();
  render_request->SetClientData(this);
  render_request->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<VtkGLWidget*>(client)->update();
  });
  interactor_->AddObserver(vtkCommand::RenderEvent, render_request);
  interactor_->Enable();
}

VtkGLWidget::~VtkGLWidget() {
  if (gl_usable_ && context()) {
    makeCurrent();
    window_->Finalize();
    doneCurrent();
  }
}

vtkRenderer* VtkGLWidget::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkGLWidget::renderWindow() const { return window_; }

void VtkGLWidget::initializeGL() {
  surface_ = context()->surface();
  const QSurfaceFormat fmt = context()->format();
  const bool new_enough = fmt.majorVersion() > 3 || (fmt.majorVersion() == 3 && fmt.minorVersion() >= 2);
  if (!context()->isValid() || !new_enough) {
    emit glUnavailable(tr("The 3-D view needs OpenGL 3.2; this display offers %1.%2.")
                           .arg(fmt.majorVersion())
                           .arg(fmt.minorVersion()));
    return;
  }
  window_->SetIsCurrent(true);
  window_->OpenGLInitContext();
  gl_usable_ = true;
}

void VtkGLWidget::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  const int pw = static_cast<int>(w * dpr);
  const int ph = static_cast<int>(h * dpr);
  window_->SetSize(pw, ph);
  interactor_->SetSize(pw, ph);
}

void VtkGLWidget::paintGL() {
  if (!gl_usable_) {
    context()->functions()->glClearColor(0.12f, 0.13f, 0.15f, 1.0f);
    context()->functions()->glClear(GL_COLOR_BUFFER_BIT);
    return;
  }
  ++frames_drawn_;
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);  // Qt leaves GL_LESS; VTK expects GL_LEQUAL
  window_->SetReadyForRendering(true);
  window_->Render();
  window_->SetReadyForRendering(false);
  state->Pop();

  // Copy VTK's display framebuffer into the widget's own framebuffer object.
  const int w = window_->GetSize()[0];
  const int h = window_->GetSize()[1];
  state->PushDrawFramebufferBinding();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  window_->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopDrawFramebufferBinding();
}

void VtkGLWidget::forwardMouse(QMouseEvent* event, unsigned long vtk_event) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = event->position() * dpr;
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()),
                                        (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                        (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  interactor_->InvokeEvent(vtk_event, event);
}

void VtkGLWidget::mousePressEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
}

void VtkGLWidget::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonReleaseEvent); break;
    default: break;
  }
}

void VtkGLWidget::mouseMoveEvent(QMouseEvent* event) { forwardMouse(event, vtkCommand::MouseMoveEvent); }

void VtkGLWidget::wheelEvent(QWheelEvent* event) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = event->position() * dpr;
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()));
  const int delta = event->angleDelta().y();
  if (delta > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  if (delta < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  event->accept();
}

}  // namespace bath
