#include "docksight/ui/scene/scene_view.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <vector>

#include <Eigen/Eigenvalues>
#include <QMouseEvent>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

namespace docksight::ui {

namespace {

constexpr std::size_t kMaxTrailPoints = 4000;
constexpr double kEllipsoidSigma = 2.0;

vtkSmartPointer<vtkActor> actorFor(vtkAlgorithmOutput* port) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

void setMatrix(vtkMatrix4x4* matrix, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) matrix->SetElement(row, col, rotation(row, col));
    matrix->SetElement(row, 3, translation(row));
    matrix->SetElement(3, row, 0.0);
  }
  matrix->SetElement(3, 3, 1.0);
  matrix->Modified();
}

// vtkCylinderSource's axis is y; the hull's is body x.
Eigen::Matrix3d cylinderToBodyX() {
  Eigen::Matrix3d r;
  r << 0, 1, 0,  //
      -1, 0, 0,  //
      0, 0, 1;
  return r;  // maps y -> x
}

std::array<double, 3> ledRgb(core::LedColour colour) {
  switch (colour) {
    case core::LedColour::Green: return {0.3, 1.0, 0.3};
    case core::LedColour::Blue: return {0.4, 0.6, 1.0};
    case core::LedColour::Red: return {1.0, 0.3, 0.3};
    case core::LedColour::White: break;
  }
  return {1.0, 1.0, 0.9};
}

struct Body {
  vtkSmartPointer<vtkActor> hull;
  std::vector<vtkSmartPointer<vtkActor>> leds;
  std::vector<Eigen::Vector3d> led_positions_m;
  bool shown = false;

  void show(bool on) {
    shown = on;
    if (hull) hull->SetVisibility(on);
    for (auto& led : leds) led->SetVisibility(on);
  }
  void place(const core::Pose& pose) {
    const Eigen::Matrix3d rotation = pose.rotation();
    setMatrix(hull->GetUserMatrix(), rotation * cylinderToBodyX(), pose.position_m);
    for (std::size_t i = 0; i < leds.size(); ++i)
      setMatrix(leds[i]->GetUserMatrix(), rotation, pose.toCamera(led_positions_m[i]));
  }
};

struct Trail {
  std::deque<Eigen::Vector3d> points;
  vtkNew<vtkPolyData> data;
  vtkSmartPointer<vtkActor> actor;

  void rebuild() {
    vtkNew<vtkPoints> vtk_points;
    vtk_points->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
      vtk_points->SetPoint(static_cast<vtkIdType>(i), points[i].x(), points[i].y(), points[i].z());
    vtkNew<vtkCellArray> lines;
    if (points.size() >= 2) {
      lines->InsertNextCell(static_cast<vtkIdType>(points.size()));
      for (std::size_t i = 0; i < points.size(); ++i) lines->InsertCellPoint(static_cast<vtkIdType>(i));
    }
    data->SetPoints(vtk_points);
    data->SetLines(lines);
    data->Modified();
  }
  void add(const Eigen::Vector3d& point) {
    points.push_back(point);
    while (points.size() > kMaxTrailPoints) points.pop_front();
  }
};

}  // namespace

struct SceneView::Scene {
  vtkNew<vtkRenderer> renderer;
  core::CameraModel camera;
  core::UuvModel uuv;
  double depth_m = 15.0;  // frustum length

  vtkSmartPointer<vtkActor> camera_body;
  vtkNew<vtkPolyData> frustum_data;
  vtkSmartPointer<vtkActor> frustum;
  vtkNew<vtkPolyData> rings_data;
  vtkSmartPointer<vtkActor> rings;
  vtkNew<vtkPolyData> homing_data;
  vtkSmartPointer<vtkActor> homing;
  Body estimate;
  Body ghost;
  Trail trail;
  Trail truth_trail;
  vtkSmartPointer<vtkActor> ellipsoid;
  std::array<double, 3> ellipsoid_axes_m{0.0, 0.0, 0.0};
  std::int64_t last_timestamp_ns = 0;
  bool has_timestamp = false;
  ScenePreset preset = ScenePreset::Oblique;
  bool framed_uuv = false;
  bool operator_moved = false;

  Scene() {
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.02, 0.05, 0.10);
    renderer->SetBackground2(0.10, 0.22, 0.32);
    renderer->SetBackgroundAlpha(1.0);

    vtkNew<vtkCubeSource> cube;
    cube->SetXLength(0.25);
    cube->SetYLength(0.18);
    cube->SetZLength(0.18);
    cube->SetCenter(-0.125, 0.0, 0.0);
    camera_body = actorFor(cube->GetOutputPort());
    camera_body->GetProperty()->SetColor(0.55, 0.55, 0.6);
    renderer->AddActor(camera_body);

    frustum = actorFor(frustum_data);
    frustum->GetProperty()->SetColor(0.85, 0.85, 0.85);
    frustum->GetProperty()->SetLineWidth(1.0);
    frustum->GetProperty()->LightingOff();
    renderer->AddActor(frustum);

    rings = actorFor(rings_data);
    rings->GetProperty()->SetColor(0.35, 0.45, 0.55);
    rings->GetProperty()->LightingOff();
    renderer->AddActor(rings);

    homing = actorFor(homing_data);
    homing->GetProperty()->SetColor(1.0, 0.4, 1.0);
    homing->GetProperty()->SetLineWidth(2.0);
    homing->GetProperty()->LightingOff();
    homing->SetVisibility(false);
    renderer->AddActor(homing);

    trail.actor = actorFor(trail.data);
    trail.actor->GetProperty()->SetColor(1.0, 0.85, 0.2);
    trail.actor->GetProperty()->SetLineWidth(2.0);
    trail.actor->GetProperty()->LightingOff();
    renderer->AddActor(trail.actor);
    truth_trail.actor = actorFor(truth_trail.data);
    truth_trail.actor->GetProperty()->SetColor(0.3, 0.9, 1.0);
    truth_trail.actor->GetProperty()->SetOpacity(0.6);
    truth_trail.actor->GetProperty()->LightingOff();
    renderer->AddActor(truth_trail.actor);

    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(16);
    ellipsoid = actorFor(sphere->GetOutputPort());
    ellipsoid->GetProperty()->SetColor(1.0, 0.25, 0.25);
    ellipsoid->GetProperty()->SetOpacity(0.35);
    vtkNew<vtkMatrix4x4> ellipsoid_matrix;
    ellipsoid->SetUserMatrix(ellipsoid_matrix);
    ellipsoid->SetVisibility(false);
    renderer->AddActor(ellipsoid);
    rebuildCameraGeometry();
  }

  void buildBody(Body& body, bool is_ghost) {
    if (body.hull) renderer->RemoveActor(body.hull);
    for (auto& led : body.leds) renderer->RemoveActor(led);
    body.leds.clear();
    body.led_positions_m.clear();
    vtkNew<vtkCylinderSource> cylinder;
    cylinder->SetRadius(std::max(uuv.hull.radius_m, 0.01));
    cylinder->SetHeight(std::max(uuv.hull.length_m, 0.05));
    cylinder->SetResolution(32);
    cylinder->CappingOn();
    body.hull = actorFor(cylinder->GetOutputPort());
    vtkNew<vtkMatrix4x4> hull_matrix;
    body.hull->SetUserMatrix(hull_matrix);
    if (is_ghost) {
      body.hull->GetProperty()->SetColor(0.3, 0.9, 1.0);
      body.hull->GetProperty()->SetOpacity(0.5);
    } else {
      body.hull->GetProperty()->SetColor(1.0, 0.55, 0.05);
      body.hull->GetProperty()->SetSpecular(0.3);
    }
    renderer->AddActor(body.hull);
    const double led_radius = std::clamp(uuv.hull.radius_m * 0.45, 0.02, 0.2);
    for (const auto& led : uuv.leds) {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetRadius(is_ghost ? led_radius * 0.8 : led_radius);
      sphere->SetThetaResolution(12);
      sphere->SetPhiResolution(8);
      auto actor = actorFor(sphere->GetOutputPort());
      vtkNew<vtkMatrix4x4> matrix;
      actor->SetUserMatrix(matrix);
      const auto rgb = ledRgb(led.colour);
      actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
      actor->GetProperty()->SetAmbient(is_ghost ? 0.3 : 1.0);
      actor->GetProperty()->SetDiffuse(is_ghost ? 0.7 : 0.0);
      if (is_ghost) actor->GetProperty()->SetOpacity(0.35);
      renderer->AddActor(actor);
      body.leds.push_back(actor);
      body.led_positions_m.push_back(led.position_m);
    }
    body.show(false);
  }

  void rebuildCameraGeometry() {
    // The field of view: rays through the image corners out to depth_m, and a rectangle every
    // 5 m along them.
    std::vector<Eigen::Vector3d> directions;
    const double w = camera.width_px;
    const double h = camera.height_px;
    for (const auto& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0), Eigen::Vector2d(w, h), Eigen::Vector2d(0, h)}) {
      const auto ray = camera.unproject(corner);
      if (!ray || ray->direction.x() <= 1e-6) return;
      directions.push_back(ray->direction / ray->direction.x());  // unit xi
    }
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    const vtkIdType origin = points->InsertNextPoint(0.0, 0.0, 0.0);
    std::vector<double> depths;
    for (double d = 5.0; d < depth_m; d += 5.0) depths.push_back(d);
    depths.push_back(depth_m);
    for (const double d : depths) {
      vtkIdType first = -1;
      vtkIdType previous = -1;
      for (const auto& direction : directions) {
        const Eigen::Vector3d p = direction * d;
        const vtkIdType id = points->InsertNextPoint(p.x(), p.y(), p.z());
        if (first < 0) first = id;
        if (previous >= 0) {
          const vtkIdType segment[2] = {previous, id};
          lines->InsertNextCell(2, segment);
        }
        if (d == depth_m) {
          const vtkIdType ray[2] = {origin, id};
          lines->InsertNextCell(2, ray);
        }
        previous = id;
      }
      const vtkIdType closing[2] = {previous, first};
      lines->InsertNextCell(2, closing);
    }
    frustum_data->SetPoints(points);
    frustum_data->SetLines(lines);
    frustum_data->Modified();

    // Range rings on the camera's horizontal plane, every 2 m, across the field of view and a
    // little beyond, to read range at a glance.
    vtkNew<vtkPoints> ring_points;
    vtkNew<vtkCellArray> ring_lines;
    const double half_fov = std::min(camera.horizontalFov_rad() / 2.0 + 0.2, std::numbers::pi / 2.0);
    for (double r = 2.0; r <= depth_m + 1e-9; r += 2.0) {
      constexpr int kSteps = 40;
      vtkIdType previous = -1;
      for (int i = 0; i <= kSteps; ++i) {
        const double a = -half_fov + 2.0 * half_fov * i / kSteps;
        const vtkIdType id = ring_points->InsertNextPoint(r * std::cos(a), r * std::sin(a), 0.0);
        if (previous >= 0) {
          const vtkIdType segment[2] = {previous, id};
          ring_lines->InsertNextCell(2, segment);
        }
        previous = id;
      }
    }
    rings_data->SetPoints(ring_points);
    rings_data->SetLines(ring_lines);
    rings_data->Modified();
  }

  void showHoming(bool on, double bearing_rad, double elevation_rad) {
    homing->SetVisibility(on);
    if (!on) return;
    const Eigen::Vector3d direction = core::Pose::positionFromSpherical(depth_m, bearing_rad, elevation_rad);
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0.0, 0.0, 0.0);
    points->InsertNextPoint(direction.x(), direction.y(), direction.z());
    vtkNew<vtkCellArray> lines;
    const vtkIdType segment[2] = {0, 1};
    lines->InsertNextCell(2, segment);
    homing_data->SetPoints(points);
    homing_data->SetLines(lines);
    homing_data->Modified();
  }

  void showEllipsoid(const core::Pose& pose, const std::optional<core::Matrix6d>& covariance) {
    ellipsoid_axes_m = {0.0, 0.0, 0.0};
    if (!covariance || !covariance->allFinite()) {
      ellipsoid->SetVisibility(false);
      return;
    }
    const Eigen::Matrix3d position_covariance = covariance->topLeftCorner<3, 3>();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(0.5 * (position_covariance + position_covariance.transpose()));
    if (solver.info() != Eigen::Success) {
      ellipsoid->SetVisibility(false);
      return;
    }
    const Eigen::Vector3d variances = solver.eigenvalues().cwiseMax(0.0);
    const Eigen::Vector3d semi_axes = kEllipsoidSigma * variances.cwiseSqrt();
    if (!(semi_axes.maxCoeff() > 0.0)) {
      ellipsoid->SetVisibility(false);
      return;
    }
    const Eigen::Matrix3d shape = solver.eigenvectors() * semi_axes.asDiagonal();
    setMatrix(ellipsoid->GetUserMatrix(), shape, pose.position_m);
    std::array<double, 3> axes{semi_axes(0), semi_axes(1), semi_axes(2)};
    std::sort(axes.begin(), axes.end(), std::greater<>());
    ellipsoid_axes_m = axes;
    ellipsoid->SetVisibility(true);
  }

  void applyPreset(ScenePreset preset, double aspect) {
    vtkCamera* view = renderer->GetActiveCamera();
    const double d = depth_m;
    Eigen::Vector3d focus(0.45 * d, 0.0, 0.0);
    const Body* known = estimate.shown ? &estimate : ghost.shown ? &ghost : nullptr;
    double span = d;
    if (known != nullptr) {
      // Frame the camera and the UUV together.
      const vtkMatrix4x4* m = known->hull->GetUserMatrix();
      const Eigen::Vector3d uuv_position(m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3));
      focus = 0.5 * uuv_position;
      span = std::clamp(uuv_position.norm() * 1.2, 3.0, d);
    }
    view->SetViewAngle(30.0);
    switch (preset) {
      case ScenePreset::Oblique:
        view->SetFocalPoint(focus.x(), focus.y(), focus.z());
        // From above and to starboard, so that range runs left to right on screen.
        view->SetPosition(focus.x() - 0.55 * span, focus.y() + 0.75 * span, focus.z() - 0.5 * span);
        view->SetViewUp(0.0, 0.0, -1.0);
        break;
      case ScenePreset::FromCamera: {
        // The docking camera's own view (its vertical field of view).
        const double vertical_fov_deg = 2.0 * std::atan(camera.height_px / (2.0 * camera.fy_px)) * 180.0 / std::numbers::pi;
        view->SetViewAngle(std::clamp(vertical_fov_deg, 5.0, 120.0));
        // Just in front of the camera body, which would otherwise fill the view.
        view->SetPosition(0.05, 0.0, 0.0);
        view->SetFocalPoint(d / 2.0, 0.0, 0.0);
        view->SetViewUp(0.0, 0.0, -1.0);
        break;
      }
      case ScenePreset::Side:
        view->SetFocalPoint(focus.x(), focus.y(), focus.z());
        view->SetPosition(focus.x(), focus.y() + 1.8 * span, focus.z());
        view->SetViewUp(0.0, 0.0, -1.0);
        break;
      case ScenePreset::Top:
        view->SetFocalPoint(focus.x(), focus.y(), focus.z());
        view->SetPosition(focus.x(), focus.y(), focus.z() - 1.8 * span);
        view->SetViewUp(1.0, 0.0, 0.0);
        break;
      case ScenePreset::Fit:
        renderer->ResetCamera();
        break;
    }
    (void)aspect;
    renderer->ResetCameraClippingRange();
  }
};

SceneView::SceneView(QWidget* parent) : VtkRenderWidget(parent), scene_(std::make_unique<Scene>()) {
  setObjectName(QStringLiteral("sceneView"));
  renderWindow()->AddRenderer(scene_->renderer);
  scene_->buildBody(scene_->estimate, false);
  scene_->buildBody(scene_->ghost, true);
  setPreset(ScenePreset::Oblique);
  setMinimumSize(200, 150);
}

SceneView::~SceneView() = default;

void SceneView::setModels(const core::CameraModel& camera, const core::UuvModel& uuv) {
  scene_->camera = camera;
  scene_->uuv = uuv;
  scene_->rebuildCameraGeometry();
  scene_->buildBody(scene_->estimate, false);
  scene_->buildBody(scene_->ghost, true);
  clearTrails();
  scene_->framed_uuv = false;
  setPreset(ScenePreset::Oblique);
}

void SceneView::showResult(const core::FrameResult& result) {
  Scene& s = *scene_;
  // A source that starts again (a looping simulator, a rewound file) starts new trails.
  if (s.has_timestamp && result.timestamp_ns < s.last_timestamp_ns) {
    s.trail.points.clear();
    s.truth_trail.points.clear();
  }
  s.has_timestamp = true;
  s.last_timestamp_ns = result.timestamp_ns;

  const auto pose = result.bestPose();
  double range_m = 0.0;
  if (pose && pose->isFinite()) {
    s.estimate.place(*pose);
    s.estimate.show(true);
    s.trail.add(pose->position_m);
    range_m = pose->range_m();
    std::optional<core::Matrix6d> covariance;
    if (result.estimate && result.estimate->valid) covariance = result.estimate->covariance;
    else if (result.measurement && result.measurement->covariance) covariance = result.measurement->covariance;
    s.showEllipsoid(*pose, covariance);
  } else {
    s.estimate.show(false);
    s.showEllipsoid(core::Pose{}, std::nullopt);
  }
  const bool homing = !pose && result.measurement && result.measurement->homing_only;
  s.showHoming(homing, homing ? result.measurement->bearing_rad : 0.0, homing ? result.measurement->elevation_rad : 0.0);

  if (result.frame && result.frame->truth && result.frame->truth->pose.isFinite()) {
    s.ghost.place(result.frame->truth->pose);
    s.ghost.show(true);
    s.truth_trail.add(result.frame->truth->pose.position_m);
    range_m = std::max(range_m, result.frame->truth->pose.range_m());
  } else {
    s.ghost.show(false);
  }
  s.trail.rebuild();
  s.truth_trail.rebuild();
  // The first sight of the UUV frames it, unless the operator has moved the view since.
  if (!s.framed_uuv && (s.estimate.shown || s.ghost.shown)) {
    s.framed_uuv = true;
    if (!s.operator_moved) s.applyPreset(s.preset, 1.0);
  }

  // Keep the field of view long enough to contain the UUV.
  const double wanted_depth = std::max(15.0, std::ceil(range_m * 1.25 / 5.0) * 5.0);
  if (wanted_depth > s.depth_m) {
    s.depth_m = wanted_depth;
    s.rebuildCameraGeometry();
  }
  s.renderer->ResetCameraClippingRange();
  requestRender();
}

void SceneView::setPreset(ScenePreset preset) {
  scene_->preset = preset;
  scene_->operator_moved = false;
  scene_->applyPreset(preset, height() > 0 ? static_cast<double>(width()) / height() : 1.0);
  requestRender();
}

ScenePreset SceneView::preset() const { return scene_->preset; }

void SceneView::clearTrails() {
  scene_->trail.points.clear();
  scene_->truth_trail.points.clear();
  scene_->trail.rebuild();
  scene_->truth_trail.rebuild();
  requestRender();
}

bool SceneView::uuvShown() const { return scene_->estimate.shown; }
bool SceneView::ghostShown() const { return scene_->ghost.shown; }
bool SceneView::ellipsoidShown() const { return scene_->ellipsoid->GetVisibility() != 0; }
bool SceneView::homingRayShown() const { return scene_->homing->GetVisibility() != 0; }
std::size_t SceneView::trailPoints() const { return scene_->trail.points.size(); }
std::array<double, 3> SceneView::ellipsoidSemiAxes_m() const { return scene_->ellipsoid_axes_m; }

void SceneView::mousePressEvent(QMouseEvent* event) {
  dragging_ = event->button();
  panning_ = event->button() == Qt::RightButton || event->button() == Qt::MiddleButton ||
             (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
  last_mouse_ = event->position();
  event->accept();
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
  if (dragging_ == Qt::NoButton) return;
  const QPointF delta = event->position() - last_mouse_;
  last_mouse_ = event->position();
  vtkCamera* view = scene_->renderer->GetActiveCamera();
  if (panning_) {
    // Move the camera and its focal point in the view plane so the scene follows the cursor.
    double position[3], focal[3], up[3];
    view->GetPosition(position);
    view->GetFocalPoint(focal);
    view->GetViewUp(up);
    const Eigen::Vector3d p(position[0], position[1], position[2]);
    const Eigen::Vector3d f(focal[0], focal[1], focal[2]);
    const Eigen::Vector3d u = Eigen::Vector3d(up[0], up[1], up[2]).normalized();
    const Eigen::Vector3d forward = (f - p).normalized();
    const Eigen::Vector3d right = forward.cross(u).normalized();
    const double metres_per_pixel =
        2.0 * (f - p).norm() * std::tan(view->GetViewAngle() * std::numbers::pi / 360.0) / std::max(height(), 1);
    const Eigen::Vector3d shift = (-delta.x() * right + delta.y() * u) * metres_per_pixel;
    const Eigen::Vector3d new_position = p + shift;
    const Eigen::Vector3d new_focal = f + shift;
    view->SetPosition(new_position.x(), new_position.y(), new_position.z());
    view->SetFocalPoint(new_focal.x(), new_focal.y(), new_focal.z());
  } else {
    view->Azimuth(-0.4 * delta.x());
    view->Elevation(0.4 * delta.y());
    view->OrthogonalizeViewUp();
  }
  scene_->operator_moved = true;
  scene_->renderer->ResetCameraClippingRange();
  requestRender();
  event->accept();
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
  dragging_ = Qt::NoButton;
  panning_ = false;
  event->accept();
}

void SceneView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0) return;
  scene_->renderer->GetActiveCamera()->Dolly(std::pow(1.15, steps));
  scene_->operator_moved = true;
  scene_->renderer->ResetCameraClippingRange();
  requestRender();
  event->accept();
}

}  // namespace docksight::ui
