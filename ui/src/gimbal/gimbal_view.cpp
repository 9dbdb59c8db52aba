#include "rinscal/ui/gimbal/gimbal_view.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkAxesActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLineSource.h>
#include <vtkNew.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricTorus.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSignalBlocker>
#include <QSlider>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>
#include <vector>

#include "rinscal/math/units.h"
#include "rinscal/ui/gimbal/gimbal_scene.h"
#include "rinscal/ui/gimbal/playback_controller.h"

namespace rinscal::ui {

namespace {

// Scene dimensions (m): a bench-top two-axis table.
constexpr double kOuterRingRadius = 0.33, kInnerRingRadius = 0.25, kImuEdge = 0.14, kArrowLength = 0.24;

Matrix4 rotX(double deg) { return make_matrix4(rot_x(units::deg(deg))); }
Matrix4 rotY(double deg) { return make_matrix4(rot_y(units::deg(deg))); }
Matrix4 rotZ(double deg) { return make_matrix4(rot_z(units::deg(deg))); }
Matrix4 translate(double x, double y, double z) { return make_matrix4(Mat3::Identity(), Vec3(x, y, z)); }

}  // namespace

// One moving part: an actor on a source, placed by pose * local.
struct Part {
  vtkSmartPointer<vtkActor> actor;
  vtkSmartPointer<vtkTransform> transform;
  Matrix4 local;
};

struct GimbalView::Scene {
  QVTKOpenGLNativeWidget* widget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTextActor> info, letters;
  std::vector<Part> base, outer, inner, imu;
  vtkNew<vtkBillboardTextActor3D> labels[3];
  vtkNew<vtkLineSource> leverLine;
  vtkNew<vtkActor> leverActor, centreActor;

  Part addPart(vtkPolyDataAlgorithm* source, const Matrix4& local, double r, double g, double b,
               double specular = 0.3) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(source->GetOutputPort());
    Part part{vtkSmartPointer<vtkActor>::New(), vtkSmartPointer<vtkTransform>::New(), local};
    part.actor->SetMapper(mapper);
    part.actor->GetProperty()->SetColor(r, g, b);
    part.actor->GetProperty()->SetSpecular(specular);
    part.actor->GetProperty()->SetSpecularPower(30);
    part.actor->SetUserTransform(part.transform);
    renderer->AddActor(part.actor);
    return part;
  }
  Part cube(double x, double y, double z, const Matrix4& local, double r, double g, double b) {
    vtkNew<vtkCubeSource> s;
    s->SetXLength(x), s->SetYLength(y), s->SetZLength(z);
    return addPart(s, local, r, g, b);
  }
  // A cylinder along the local z axis from z0 to z1.
  Part rod(double radius, double z0, double z1, const Matrix4& local, double r, double g, double b) {
    vtkNew<vtkCylinderSource> s;
    s->SetRadius(radius), s->SetHeight(z1 - z0), s->SetResolution(24);
    // vtkCylinderSource is along y: turn it onto z and move it into place.
    return addPart(s, multiply(local, multiply(translate(0, 0, (z0 + z1) / 2), rotX(90))), r, g, b);
  }
  Part torus(double radius, double tube, const Matrix4& local, double r, double g, double b) {
    vtkNew<vtkParametricTorus> t;
    t->SetRingRadius(radius);
    t->SetCrossSectionRadius(tube);
    vtkNew<vtkParametricFunctionSource> s;
    s->SetParametricFunction(t);
    s->SetUResolution(96), s->SetVResolution(16);
    return addPart(s, local, r, g, b, 0.5);
  }
  // An arrow along the local x axis.
  Part arrow(const Matrix4& local, double r, double g, double b) {
    vtkNew<vtkArrowSource> s;
    s->SetShaftRadius(0.025), s->SetTipRadius(0.07), s->SetTipLength(0.25);
    s->SetShaftResolution(16), s->SetTipResolution(24);
    Matrix4 scale{};
    scale[0] = scale[5] = scale[10] = kArrowLength;
    scale[15] = 1;
    return addPart(s, multiply(local, scale), r, g, b);
  }

  void build() {
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.93, 0.95, 0.97);
    renderer->SetBackground2(0.62, 0.69, 0.78);
    window->AddRenderer(renderer);

    // Marble / base slab with the two pedestals of the outer axis (fixed in b).
    const Matrix4 I = make_matrix4(Mat3::Identity());
    base.push_back(cube(0.95, 0.75, 0.05, translate(0, 0, -0.445), 0.68, 0.70, 0.72));
    for (double sx : {-1.0, 1.0}) {
      base.push_back(cube(0.06, 0.12, 0.42, translate(sx * 0.42, 0, -0.21), 0.30, 0.34, 0.40));
      base.push_back(
          rod(0.016, 0.0, 0.1, multiply(translate(sx * 0.32, 0, 0), rotY(sx * 90)), 0.55, 0.57, 0.60));
    }
    // Outer ring: in the b x-z plane at outer = 0, turns about b x.
    outer.push_back(torus(kOuterRingRadius, 0.018, rotX(90), 0.22, 0.42, 0.72));
    for (double sz : {-1.0, 1.0})  // inner-axis bearings
      outer.push_back(rod(0.022, sz > 0 ? kInnerRingRadius : -kOuterRingRadius,
                          sz > 0 ? kOuterRingRadius : -kInnerRingRadius, I, 0.22, 0.42, 0.72));
    // Inner ring: in the I y-z plane at inner = 0, turns about I z.
    inner.push_back(torus(kInnerRingRadius, 0.015, rotY(90), 0.90, 0.58, 0.18));
    for (double sy : {-1.0, 1.0})  // IMU mounts along y
      inner.push_back(rod(0.012, 0.0, kInnerRingRadius - kImuEdge / 2,
                          multiply(translate(0, sy * kImuEdge / 2, 0), rotX(sy > 0 ? -90 : 90)), 0.70, 0.72,
                          0.75));
    // IMU block with its x, y, z arrows (red, green, blue).
    imu.push_back(cube(kImuEdge, kImuEdge, kImuEdge, I, 0.86, 0.87, 0.89));
    imu.push_back(arrow(I, 0.85, 0.15, 0.12));
    imu.push_back(arrow(rotZ(90), 0.15, 0.65, 0.20));
    imu.push_back(arrow(rotY(-90), 0.15, 0.35, 0.90));
    const char* names[3] = {"x", "y", "z"};
    const double colours[3][3] = {{0.75, 0.1, 0.1}, {0.05, 0.5, 0.1}, {0.1, 0.2, 0.8}};
    for (int k = 0; k < 3; ++k) {
      labels[k]->SetInput(names[k]);
      labels[k]->GetTextProperty()->SetFontSize(20);
      labels[k]->GetTextProperty()->BoldOn();
      labels[k]->GetTextProperty()->SetColor(colours[k][0], colours[k][1], colours[k][2]);
      renderer->AddActor(labels[k]);
    }
    // N-E-U triad on the marble corner (fixed in n).
    vtkNew<vtkAxesActor> enu;
    vtkNew<vtkTransform> enuAt;
    enuAt->Translate(-0.40, -0.30, -0.42);
    enu->SetUserTransform(enuAt);
    enu->SetTotalLength(0.16, 0.16, 0.16);
    enu->SetXAxisLabelText("E");
    enu->SetYAxisLabelText("N");
    enu->SetZAxisLabelText("U");
    enu->SetShaftTypeToCylinder();
    enu->SetCylinderRadius(0.03);
    for (vtkCaptionActor2D* c :
         {enu->GetXAxisCaptionActor2D(), enu->GetYAxisCaptionActor2D(), enu->GetZAxisCaptionActor2D()}) {
      c->GetCaptionTextProperty()->SetColor(0.1, 0.12, 0.15);
      c->GetCaptionTextProperty()->ShadowOff();
      c->GetCaptionTextProperty()->ItalicOff();
      c->GetCaptionTextProperty()->SetFontSize(14);
      c->GetTextActor()->SetTextScaleModeToNone();
    }
    renderer->AddActor(enu);
    // Rotation centre and outer lever arm (to scale, shown when set).
    vtkNew<vtkSphereSource> centre;
    centre->SetRadius(0.012);
    vtkNew<vtkPolyDataMapper> centreMapper;
    centreMapper->SetInputConnection(centre->GetOutputPort());
    centreActor->SetMapper(centreMapper);
    centreActor->GetProperty()->SetColor(0.85, 0.1, 0.6);
    renderer->AddActor(centreActor);
    vtkNew<vtkPolyDataMapper> leverMapper;
    leverMapper->SetInputConnection(leverLine->GetOutputPort());
    leverActor->SetMapper(leverMapper);
    leverActor->GetProperty()->SetColor(0.85, 0.1, 0.6);
    leverActor->GetProperty()->SetLineWidth(3);
    renderer->AddActor(leverActor);

    for (vtkTextActor* t : {info.Get(), letters.Get()}) {
      t->GetTextProperty()->SetColor(0.08, 0.10, 0.14);
      t->GetTextProperty()->SetFontFamilyToArial();
      renderer->AddViewProp(t);
    }
    info->GetTextProperty()->SetFontSize(13);
    info->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    info->GetPositionCoordinate()->SetValue(0.02, 0.02);
    letters->GetTextProperty()->SetFontSize(26);
    letters->GetTextProperty()->BoldOn();
    letters->GetTextProperty()->SetJustificationToRight();
    letters->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    letters->GetPositionCoordinate()->SetValue(0.97, 0.90);

    auto* cam = renderer->GetActiveCamera();
    cam->SetFocalPoint(0, 0, -0.08);
    cam->SetPosition(1.65, -2.15, 1.05);
    cam->SetViewUp(0, 0, 1);
    cam->SetViewAngle(30);
  }

  static void place(std::vector<Part>& parts, const Matrix4& pose) {
    for (Part& p : parts) p.transform->SetMatrix(multiply(pose, p.local).data());
  }
};

bool GimbalView::openGLUsable() {
  static const bool usable = [] {
    if (qEnvironmentVariableIsSet("RINSCAL_NO_OPENGL")) return false;
    QOffscreenSurface surface;
    surface.setFormat(QSurfaceFormat::defaultFormat());
    surface.create();
    if (!surface.isValid()) return false;
    QOpenGLContext context;
    context.setFormat(QSurfaceFormat::defaultFormat());
    if (!context.create() || !context.makeCurrent(&surface)) return false;
    const QSurfaceFormat f = context.format();
    context.doneCurrent();
    // VTK's OpenGL2 backend needs 3.2 core.
    return f.majorVersion() > 3 || (f.majorVersion() == 3 && f.minorVersion() >= 2);
  }();
  return usable;
}

GimbalView::GimbalView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  if (openGLUsable()) {
    scene_ = std::make_unique<Scene>();
    scene_->widget = new QVTKOpenGLNativeWidget(this);
    scene_->widget->setObjectName(QStringLiteral("vtkWidget"));
    scene_->widget->setRenderWindow(scene_->window);
    scene_->build();
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    scene_->window->GetInteractor()->SetInteractorStyle(style);
    layout->addWidget(scene_->widget);
    renderTimer_ = new QTimer(this);
    renderTimer_->setSingleShot(true);
    renderTimer_->setInterval(15);  // coalesce fast sources (live encoders) to one render
    connect(renderTimer_, &QTimer::timeout, this, [this] { scene_->widget->renderWindow()->Render(); });
  } else {
    placeholder_ = new QLabel(tr("<b>3-D view needs OpenGL</b><br>No OpenGL 3.2 context is available on this "
                                 "display (for example QT_QPA_PLATFORM=offscreen).<br>The path editor and "
                                 "playback work without it."),
                              this);
    placeholder_->setObjectName(QStringLiteral("glPlaceholder"));
    placeholder_->setAlignment(Qt::AlignCenter);
    placeholder_->setWordWrap(true);
    placeholder_->setStyleSheet(QStringLiteral(
        "QLabel { background: #eef1f5; color: #3c4654; border: 1px dashed #9aa6b5; padding: 24px; }"));
    layout->addWidget(placeholder_);
  }
  setMinimumSize(320, 260);
  updateScene();
}

GimbalView::~GimbalView() = default;

bool GimbalView::hasScene() const { return scene_ != nullptr; }

void GimbalView::setBaseAttitude(const Mat3& C_n_b) {
  C_n_b_ = C_n_b;
  updateScene();
}

void GimbalView::setOuterLeverArm(const Vec3& l_I_m) {
  l_I_m_ = l_I_m;
  updateScene();
}

void GimbalView::setGimbalAngles(double t, double outerDeg, double innerDeg) {
  t_ = t, outer_ = outerDeg, inner_ = innerDeg;
  updateScene();
}

void GimbalView::updateScene() {
  const GimbalPose pose = gimbal_pose(outer_, inner_, C_n_b_, l_I_m_);
  letters_ = pose.letters;
  overlay_ = gimbal_overlay_text(t_, outer_, inner_, letters_);
  if (placeholder_) placeholder_->setToolTip(QString::fromStdString(overlay_));
  if (!scene_) return;
  Scene::place(scene_->base, pose.base);
  Scene::place(scene_->outer, pose.outer_ring);
  Scene::place(scene_->inner, pose.inner_ring);
  Scene::place(scene_->imu, pose.imu);
  for (int k = 0; k < 3; ++k) {
    const Vec3 tip = pose.imu_centre_n + pose.C_n_I.col(k) * (kArrowLength + 0.035);
    scene_->labels[k]->SetPosition(tip.x(), tip.y(), tip.z());
  }
  const bool lever = l_I_m_.norm() > 0.0;
  scene_->leverActor->SetVisibility(lever);
  scene_->leverLine->SetPoint1(0, 0, 0);
  scene_->leverLine->SetPoint2(pose.imu_centre_n.x(), pose.imu_centre_n.y(), pose.imu_centre_n.z());
  const std::string info = gimbal_overlay_text(t_, outer_, inner_, letters_);
  scene_->info->SetInput(info.substr(0, info.find('\n')).c_str());
  scene_->letters->SetInput(("IMU x y z: " + letters_).c_str());
  renderTimer_->start();
}

QImage GimbalView::grabFrame() {
  if (!scene_) return {};
  scene_->widget->renderWindow()->Render();
  return scene_->widget->grabFramebuffer();
}

GimbalPanel::GimbalPanel(QWidget* parent) : QWidget(parent) {
  view_ = new GimbalView(this);
  controller_ = new PlaybackController(this);
  play_ = new QToolButton(this);
  play_->setObjectName(QStringLiteral("playButton"));
  play_->setIcon(QIcon(QStringLiteral(":/icons/play.svg")));
  play_->setToolTip(tr("Play / pause the path (F5)"));
  play_->setAutoRaise(true);
  play_->setIconSize(QSize(22, 22));
  speed_ = new QComboBox(this);
  speed_->setObjectName(QStringLiteral("speedCombo"));
  for (int s : {1, 2, 5, 10, 20, 50, 100}) speed_->addItem(QStringLiteral("%1×").arg(s), s);
  speed_->setCurrentIndex(3);
  speed_->setToolTip(tr("Playback speed"));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("timeSlider"));
  slider_->setToolTip(tr("Time along the path"));
  time_ = new QLabel(this);
  time_->setObjectName(QStringLiteral("timeLabel"));
  time_->setMinimumWidth(time_->fontMetrics().horizontalAdvance(QStringLiteral("0000.0 / 0000.0 s")));
  time_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(6, 2, 6, 4);
  bar->addWidget(play_);
  bar->addWidget(speed_);
  bar->addWidget(slider_, 1);
  bar->addWidget(time_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(view_, 1);
  layout->addLayout(bar);

  connect(controller_, &PlaybackController::anglesChanged, view_, &GimbalView::setGimbalAngles);
  connect(controller_, &PlaybackController::timeChanged, this, &GimbalPanel::showTime);
  connect(controller_, &PlaybackController::playingChanged, this, [this](bool playing) {
    play_->setIcon(QIcon(playing ? QStringLiteral(":/icons/pause.svg") : QStringLiteral(":/icons/play.svg")));
  });
  connect(play_, &QToolButton::clicked, controller_, &PlaybackController::togglePlay);
  connect(speed_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this](int i) { controller_->setSpeed(speed_->itemData(i).toDouble()); });
  connect(slider_, &QSlider::valueChanged, this, [this](int v) { controller_->seek(v / 10.0); });
  controller_->setSpeed(10.0);
}

void GimbalPanel::showTime(double t_s) {
  const QSignalBlocker block(slider_);
  slider_->setRange(0, static_cast<int>(std::lround(controller_->duration() * 10.0)));
  slider_->setValue(static_cast<int>(std::lround(t_s * 10.0)));
  time_->setText(QStringLiteral("%1 / %2 s").arg(t_s, 0, 'f', 1).arg(controller_->duration(), 0, 'f', 1));
}

}  // namespace rinscal::ui
