#include "ui/options_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>

namespace spheremorph::ui {

namespace {

const core::InitialMapMethod kMethods[] = {core::InitialMapMethod::Laplace, core::InitialMapMethod::Thermal,
                                           core::InitialMapMethod::Progressive};

} // namespace

PipelineOptions loadOptions(const QSettings& settings) {
  PipelineOptions o;
  core::InitialMapMethod method;
  if (core::parseInitialMapMethod(settings.value(QStringLiteral("options/initialMap")).toString().toStdString(), method))
    o.initialMap = method;
  bool ok = false;
  const double eps = settings.value(QStringLiteral("options/orientationEpsilon")).toDouble(&ok);
  if (ok) o.orientationEpsilon = eps;
  const double featureEps = settings.value(QStringLiteral("options/featureEpsilonDeg")).toDouble(&ok);
  if (ok && featureEps > 0 && featureEps <= 90) o.featureEpsilonDeg = featureEps;
  o.features = settings.value(QStringLiteral("options/features"), o.features).toBool();
  o.autoPairs = settings.value(QStringLiteral("options/autoPairs"), o.autoPairs).toBool();
  core::parseAutoPairMethod(settings.value(QStringLiteral("options/autoPairMethod")).toString().toStdString(), o.pairMethod);
  core::parsePathMethod(settings.value(QStringLiteral("options/path")).toString().toStdString(), o.path);
  core::parseInterSurfaceMethod(settings.value(QStringLiteral("options/map")).toString().toStdString(), o.map);
  const double maxError = settings.value(QStringLiteral("options/maxError")).toDouble(&ok);
  if (ok && maxError >= 0 && maxError < 0.1) o.maxError = maxError;
  o.relaxOverlay = settings.value(QStringLiteral("options/relaxOverlay"), o.relaxOverlay).toBool();
  o.sameMeshByIndex = settings.value(QStringLiteral("options/sameMeshByIndex"), o.sameMeshByIndex).toBool();
  const int frames = settings.value(QStringLiteral("options/frameCount")).toInt(&ok);
  if (ok && frames >= 2) o.frameCount = frames;
  return o;
}

void saveOptions(QSettings& settings, const PipelineOptions& o) {
  settings.setValue(QStringLiteral("options/initialMap"), QString::fromLatin1(core::initialMapName(o.initialMap)));
  settings.setValue(QStringLiteral("options/orientationEpsilon"), o.orientationEpsilon);
  settings.setValue(QStringLiteral("options/featureEpsilonDeg"), o.featureEpsilonDeg);
  settings.setValue(QStringLiteral("options/features"), o.features);
  settings.setValue(QStringLiteral("options/autoPairs"), o.autoPairs);
  settings.setValue(QStringLiteral("options/autoPairMethod"), QString::fromLatin1(core::autoPairMethodName(o.pairMethod)));
  settings.setValue(QStringLiteral("options/path"), QString::fromLatin1(core::pathMethodName(o.path)));
  settings.setValue(QStringLiteral("options/map"), QString::fromLatin1(core::interSurfaceMethodName(o.map)));
  settings.setValue(QStringLiteral("options/maxError"), o.maxError);
  settings.setValue(QStringLiteral("options/relaxOverlay"), o.relaxOverlay);
  settings.setValue(QStringLiteral("options/sameMeshByIndex"), o.sameMeshByIndex);
  settings.setValue(QStringLiteral("options/frameCount"), o.frameCount);
}

OptionsPanel::OptionsPanel(QWidget* parent) : QWidget(parent) {
  createWidgets();
  layOut();
  connectWidgets();
  setOptions(PipelineOptions{});
}

void OptionsPanel::createWidgets() {
  init_ = new QComboBox(this);
  init_->setObjectName(QStringLiteral("initialMap"));
  init_->addItem(tr("Laplacian smoothing (thesis §2.2.1)"));
  init_->addItem(tr("Brechbühler thermal latitude/longitude"));
  init_->addItem(tr("Multi-resolution embedding (default, always valid)"));
  init_->setToolTip(tr("Start of the sphere map; a start that folds falls back to the progressive embedding"));
  autoEpsilon_ = new QCheckBox(tr("automatic"), this);
  epsilon_ = new QDoubleSpinBox(this);
  epsilon_->setObjectName(QStringLiteral("orientationEpsilon"));
  epsilon_->setDecimals(6);
  epsilon_->setRange(1e-6, 0.1);
  epsilon_->setSingleStep(1e-4);
  epsilon_->setToolTip(tr("Margin of the orientation constraint (eq. 2.5): larger keeps triangles fatter"));
  map_ = new QComboBox(this);
  map_->setObjectName(QStringLiteral("map"));
  map_->addItem(tr("Low distortion, pairs exact"));
  map_->addItem(tr("Thesis feature map (ε)"));
  map_->setToolTip(tr("How B's map is made to agree with A's: every pair exact and the stretch between the "
                      "surfaces minimised, or the thesis's ε-constrained feature map"));
  featureEpsilon_ = new QDoubleSpinBox(this);
  featureEpsilon_->setObjectName(QStringLiteral("featureEpsilon"));
  featureEpsilon_->setRange(0.01, 90.0);
  featureEpsilon_->setDecimals(2);
  featureEpsilon_->setSingleStep(0.1);
  featureEpsilon_->setSuffix(QStringLiteral("°"));
  featureEpsilon_->setToolTip(tr("How far each edge's arc may change in the feature optimisation (eq. 3.3)"));
  features_ = new QCheckBox(tr("Feature-based correspondence"), this);
  features_->setObjectName(QStringLiteral("features"));
  autoPairs_ = new QCheckBox(tr("Pair automatically"), this);
  autoPairs_->setObjectName(QStringLiteral("autoPairs"));
  pairMethod_ = new QComboBox(this);
  pairMethod_->setObjectName(QStringLiteral("autoPairMethod"));
  pairMethod_->addItem(tr("Extremities"));
  pairMethod_->addItem(tr("Feature points (thesis)"));
  pairMethod_->setToolTip(tr("What is paired automatically: the tips of the models' protrusions, by their geodesic "
                             "distances and handedness whatever the poses, or the thesis's feature points in matched regions"));
  path_ = new QComboBox(this);
  path_->setObjectName(QStringLiteral("path"));
  path_->addItem(tr("As rigid as possible"));
  path_->addItem(tr("Linear (thesis)"));
  path_->setToolTip(tr("How the in-betweens move: parts turn and stretch as rigidly as they can, or every "
                       "point on a straight line"));
  maxError_ = new QDoubleSpinBox(this);
  maxError_->setObjectName(QStringLiteral("maxError"));
  maxError_->setRange(0.0, 5.0);
  maxError_->setDecimals(3);
  maxError_->setSingleStep(0.05);
  maxError_->setSuffix(tr(" % of the diagonal"));
  maxError_->setSpecialValueText(tr("exact overlay"));
  maxError_->setToolTip(tr("Compact the merged mesh: collapse edges while both ends stay this close to A and B "
                           "(fewer faces, faster playback and export)"));
  relaxOverlay_ = new QCheckBox(tr("Relax the overlay"), this);
  relaxOverlay_->setObjectName(QStringLiteral("relaxOverlay"));
  relaxOverlay_->setToolTip(tr("Move the merged vertices within their triangles and edges on the other model so that the "
                               "map between the two surfaces stretches less; off: where the two sphere maps put them"));
  sameMeshByIndex_ = new QCheckBox(tr("Same mesh: pair vertices by index"), this);
  sameMeshByIndex_->setObjectName(QStringLiteral("sameMeshByIndex"));
  sameMeshByIndex_->setToolTip(tr("Two models with the same faces (poses or edits of one mesh): vertex i of A morphs into "
                                  "vertex i of B; off: they are mapped like any two models"));
  frames_ = new QSpinBox(this);
  frames_->setObjectName(QStringLiteral("frameCount"));
  frames_->setRange(2, 10000);
  language_ = new QComboBox(this);
  language_->setObjectName(QStringLiteral("language"));
  language_->addItem(tr("System language"), QString());
  language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
  language_->addItem(QStringLiteral("Ελληνικά"), QStringLiteral("el"));
}

void OptionsPanel::layOut() {
  auto* form = new QFormLayout(this);
  form->setContentsMargins(6, 6, 6, 6);
  form->addRow(tr("Initial map"), init_);
  auto* epsRow = new QWidget(this);
  auto* epsLayout = new QHBoxLayout(epsRow);
  epsLayout->setContentsMargins(0, 0, 0, 0);
  epsLayout->addWidget(epsilon_, 1);
  epsLayout->addWidget(autoEpsilon_);
  form->addRow(tr("Orientation ε"), epsRow);
  form->addRow(tr("Correspondence map"), map_);
  form->addRow(tr("Feature ε"), featureEpsilon_);
  form->addRow(features_);
  form->addRow(autoPairs_);
  form->addRow(tr("Automatic pairs"), pairMethod_);
  form->addRow(tr("In-betweens"), path_);
  form->addRow(tr("Merged mesh"), maxError_);
  form->addRow(relaxOverlay_);
  form->addRow(sameMeshByIndex_);
  form->addRow(tr("Frames"), frames_);
  form->addRow(tr("Language"), language_);
  auto* note = new QLabel(tr("The language applies at the next start."), this);
  note->setWordWrap(true);
  form->addRow(note);
}

void OptionsPanel::connectWidgets() {
  connect(init_, &QComboBox::currentIndexChanged, this, &OptionsPanel::emitChanged);
  connect(autoEpsilon_, &QCheckBox::toggled, this, [this](bool on) {
    epsilon_->setEnabled(!on);
    emitChanged();
  });
  connect(epsilon_, &QDoubleSpinBox::editingFinished, this, &OptionsPanel::emitChanged);
  connect(featureEpsilon_, &QDoubleSpinBox::editingFinished, this, &OptionsPanel::emitChanged);
  connect(map_, &QComboBox::currentIndexChanged, this, [this](int index) {
    featureEpsilon_->setEnabled(index == 1);  // ε tunes only the thesis's map
    emitChanged();
  });
  connect(relaxOverlay_, &QCheckBox::toggled, this, &OptionsPanel::emitChanged);
  connect(sameMeshByIndex_, &QCheckBox::toggled, this, &OptionsPanel::emitChanged);
  for (QCheckBox* box : {features_, autoPairs_})
    connect(box, &QCheckBox::toggled, this, [this] {
      enablePairWidgets();
      emitChanged();
    });
  connect(pairMethod_, &QComboBox::currentIndexChanged, this, &OptionsPanel::emitChanged);
  connect(path_, &QComboBox::currentIndexChanged, this, &OptionsPanel::emitChanged);
  connect(maxError_, &QDoubleSpinBox::editingFinished, this, &OptionsPanel::emitChanged);
  connect(frames_, &QSpinBox::valueChanged, this, &OptionsPanel::emitChanged);
  connect(language_, &QComboBox::currentIndexChanged, this, [this](int) {
    if (!updating_) emit languageChanged(language_->currentData().toString());
  });
}

void OptionsPanel::enablePairWidgets() {
  autoPairs_->setEnabled(features_->isChecked());
  pairMethod_->setEnabled(features_->isChecked() && autoPairs_->isChecked());
}

void OptionsPanel::setOptions(const PipelineOptions& o) {
  updating_ = true;
  for (int i = 0; i < 3; ++i)
    if (kMethods[i] == o.initialMap) init_->setCurrentIndex(i);
  autoEpsilon_->setChecked(o.orientationEpsilon < 0);
  epsilon_->setEnabled(o.orientationEpsilon >= 0);
  if (o.orientationEpsilon >= 0) epsilon_->setValue(o.orientationEpsilon);
  featureEpsilon_->setValue(o.featureEpsilonDeg);
  map_->setCurrentIndex(o.map == core::InterSurfaceMethod::Thesis ? 1 : 0);
  featureEpsilon_->setEnabled(o.map == core::InterSurfaceMethod::Thesis);
  features_->setChecked(o.features);
  autoPairs_->setChecked(o.autoPairs);
  pairMethod_->setCurrentIndex(o.pairMethod == core::AutoPairMethod::FeaturePoints ? 1 : 0);
  enablePairWidgets();
  path_->setCurrentIndex(o.path == core::PathMethod::Rigid ? 0 : 1);
  maxError_->setValue(o.maxError * 100.0);
  relaxOverlay_->setChecked(o.relaxOverlay);
  sameMeshByIndex_->setChecked(o.sameMeshByIndex);
  frames_->setValue(o.frameCount);
  updating_ = false;
}

PipelineOptions OptionsPanel::options() const {
  PipelineOptions o;
  o.initialMap = kMethods[std::clamp(init_->currentIndex(), 0, 2)];
  o.orientationEpsilon = autoEpsilon_->isChecked() ? -1.0 : epsilon_->value();
  o.featureEpsilonDeg = featureEpsilon_->value();
  o.map = map_->currentIndex() == 1 ? core::InterSurfaceMethod::Thesis : core::InterSurfaceMethod::LowDistortion;
  o.features = features_->isChecked();
  o.autoPairs = autoPairs_->isChecked();
  o.pairMethod = pairMethod_->currentIndex() == 1 ? core::AutoPairMethod::FeaturePoints : core::AutoPairMethod::Extremities;
  o.path = path_->currentIndex() == 1 ? core::PathMethod::Linear : core::PathMethod::Rigid;
  o.maxError = maxError_->value() / 100.0;
  o.relaxOverlay = relaxOverlay_->isChecked();
  o.sameMeshByIndex = sameMeshByIndex_->isChecked();
  o.frameCount = frames_->value();
  return o;
}

void OptionsPanel::setLanguage(const QString& language) {
  updating_ = true;
  const int i = language_->findData(language);
  language_->setCurrentIndex(i < 0 ? 0 : i);
  updating_ = false;
}

void OptionsPanel::emitChanged() {
  if (!updating_) emit optionsChanged(options());
}

} // namespace spheremorph::ui
