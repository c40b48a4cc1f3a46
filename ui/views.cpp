#include "ui/views.h"

#include <QCoreApplication>

namespace spheremorph::ui {

const std::vector<View>& allViews() {
  static const std::vector<View> views = {View::ModelA,        View::ModelB,       View::SideBySide, View::SphereA,
                                          View::SphereB,       View::SphereOverlay, View::HullDistance, View::Regions,
                                          View::Features,      View::Morph};
  return views;
}

QString viewKey(View view) {
  switch (view) {
  case View::ModelA: return QStringLiteral("a");
  case View::ModelB: return QStringLiteral("b");
  case View::SideBySide: return QStringLiteral("side");
  case View::SphereA: return QStringLiteral("sphere-a");
  case View::SphereB: return QStringLiteral("sphere-b");
  case View::SphereOverlay: return QStringLiteral("overlay");
  case View::HullDistance: return QStringLiteral("hull");
  case View::Regions: return QStringLiteral("regions");
  case View::Features: return QStringLiteral("features");
  case View::Morph: return QStringLiteral("morph");
  }
  return {};
}

std::optional<View> viewFromKey(const QString& key) {
  for (View v : allViews())
    if (viewKey(v) == key.trimmed().toLower()) return v;
  return std::nullopt;
}

QStringList viewKeys() {
  QStringList keys;
  for (View v : allViews()) keys << viewKey(v);
  return keys;
}

QString viewTitle(View view) {
  switch (view) {
  case View::ModelA: return QCoreApplication::translate("View", "Model A");
  case View::ModelB: return QCoreApplication::translate("View", "Model B");
  case View::SideBySide: return QCoreApplication::translate("View", "Side by side");
  case View::SphereA: return QCoreApplication::translate("View", "Sphere map of A");
  case View::SphereB: return QCoreApplication::translate("View", "Sphere map of B");
  case View::SphereOverlay: return QCoreApplication::translate("View", "Both sphere maps");
  case View::HullDistance: return QCoreApplication::translate("View", "Hull distance");
  case View::Regions: return QCoreApplication::translate("View", "Regions and region graph");
  case View::Features: return QCoreApplication::translate("View", "Feature pairs");
  case View::Morph: return QCoreApplication::translate("View", "Morph");
  }
  return {};
}

} // namespace spheremorph::ui
