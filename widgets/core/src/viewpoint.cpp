#include "famc/widgets/core/viewpoint.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

namespace famc::widgets {

namespace {

QJsonArray ToArray(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

StatusOr<std::array<double, 3>> ToVector(const QJsonObject& object, const char* name) {
  const QJsonArray array = object.value(name).toArray();
  if (array.size() != 3) {
    return InvalidArgumentError(std::string("viewpoint: '") + name + "' must be 3 numbers");
  }
  std::array<double, 3> v{};
  for (int i = 0; i < 3; ++i) {
    if (!array[i].isDouble() || !std::isfinite(array[i].toDouble())) {
      return InvalidArgumentError(std::string("viewpoint: '") + name + "' must be finite numbers");
    }
    v[i] = array[i].toDouble();
  }
  return v;
}

}  // namespace

QString ViewpointToJson(const Viewpoint& viewpoint) {
  QJsonObject object;
  object["position"] = ToArray(viewpoint.position);
  object["focal_point"] = ToArray(viewpoint.focal_point);
  object["view_up"] = ToArray(viewpoint.view_up);
  object["view_angle"] = viewpoint.view_angle;
  object["parallel"] = viewpoint.parallel;
  object["parallel_scale"] = viewpoint.parallel_scale;
  return QString::fromUtf8(QJsonDocument(object).toJson(QJsonDocument::Compact));
}

StatusOr<Viewpoint> ViewpointFromJson(const QString& text) {
  const QJsonDocument document = QJsonDocument::fromJson(text.toUtf8());
  if (!document.isObject()) return InvalidArgumentError("viewpoint: not a JSON object");
  const QJsonObject object = document.object();
  Viewpoint viewpoint;
  FAMC_ASSIGN_OR_RETURN(viewpoint.position, ToVector(object, "position"));
  FAMC_ASSIGN_OR_RETURN(viewpoint.focal_point, ToVector(object, "focal_point"));
  FAMC_ASSIGN_OR_RETURN(viewpoint.view_up, ToVector(object, "view_up"));
  viewpoint.view_angle = object.value("view_angle").toDouble(30);
  viewpoint.parallel = object.value("parallel").toBool(false);
  viewpoint.parallel_scale = object.value("parallel_scale").toDouble(1);
  if (viewpoint.position == viewpoint.focal_point) {
    return InvalidArgumentError("viewpoint: the position equals the focal point");
  }
  const auto& up = viewpoint.view_up;
  if (up[0] == 0 && up[1] == 0 && up[2] == 0) {
    return InvalidArgumentError("viewpoint: the up vector is zero");
  }
  if (!(viewpoint.view_angle > 0 && viewpoint.view_angle < 180) ||
      !(viewpoint.parallel_scale > 0) || !std::isfinite(viewpoint.parallel_scale)) {
    return InvalidArgumentError("viewpoint: view_angle or parallel_scale out of range");
  }
  return viewpoint;
}

}  // namespace famc::widgets
