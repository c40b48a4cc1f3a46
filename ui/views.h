#pragma once
// The views the window offers, with stable keys for the command line and project files.
#include <QString>
#include <QStringList>
#include <optional>

namespace spheremorph::ui {

// What the viewer shows.
enum class View {
  ModelA,         // model A shaded
  ModelB,         // model B shaded
  SideBySide,     // A left, B right
  SphereA,        // sphere map of A, flat triangles, flipped ones red
  SphereB,        // sphere map of B
  SphereOverlay,  // both sphere maps over each other
  HullDistance,   // concavity (distance to the convex hull) as a colour map with legend
  Regions,        // feature regions in distinct colours with the region graph
  Features,       // feature points of A and B side by side with the pair lines
  Morph,          // the live GPU morph
};

// Every view in menu order.
const std::vector<View>& allViews();
// Command-line key of a view ("a", "b", "side", "sphere-a", ...).
QString viewKey(View view);
// The view with this key, if any.
std::optional<View> viewFromKey(const QString& key);
// Every key, for --help and error messages.
QStringList viewKeys();
// Translated menu title of a view.
QString viewTitle(View view);

} // namespace spheremorph::ui
