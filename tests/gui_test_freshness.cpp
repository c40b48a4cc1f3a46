// Freshness, proven (issue 16): while the GUI controller's stages run, the test edits a pair,
// changes the feature ε, toggles features off and on and replaces model B. Every time a morph or
// a feature map is shown as current, the inputs of that moment are recorded; afterwards each
// recorded result is compared with a fresh run of core/pipeline (a new store) on those inputs: bit
// for bit equal, so no out-of-date result was ever shown as current. The final morph is current
// and equals a fresh run too.
#include "gui_test_support.h"
#include "test_support.h"

#include "core/pipeline/pipeline.h"
#include "ui/pipeline_controller.h"

#include <QtTest>

#include <algorithm>
#include <functional>
#include <map>

using namespace spheremorph;
using spheremorph::test::sample;

namespace {

// The controller's inputs at one moment, as a fresh core pipeline takes them.
core::PipelineInputs inputsNow(const ui::PipelineController& c) {
  core::PipelineInputs in;
  for (int i = 0; i < 2; ++i) in.models[i] = core::pipelineModel(std::make_shared<const core::Mesh>(c.model(i)->mesh));
  in.options = c.options();
  if (c.options().features && c.pairsEdited() && c.pairs()) in.editedPairs = *c.pairs();
  return in;
}

// One edit, made when the stage named `when` starts (while it runs).
struct Edit {
  QString when;
  std::function<void(ui::PipelineController&)> apply;
  QString what;
};

} // namespace

class GuiFreshnessTest : public QObject {
  Q_OBJECT
private slots:
  void editsWhileStagesRunNeverShowStaleResults();
  void sameFacesMorphBeforeTheCorrespondence();
};

// Two models with the same faces morph by index: the window maps A once (B's sphere view shows the
// same map) and runs the feature correspondence only after the morph, for its feature views.
void GuiFreshnessTest::sameFacesMorphBeforeTheCorrespondence() {
  ui::PipelineController c;
  std::vector<QString> started;
  connect(&c, &ui::PipelineController::stageStarted, this, [&](const QString& title) { started.push_back(title); });
  c.loadModel(0, sample("hand.off"));
  c.loadModel(1, sample("hand.off"));
  QTRY_VERIFY_WITH_TIMEOUT(!c.isBusy() && c.morph() && c.isCurrent(ui::Stage::Morph) && c.correspondence(), 120000);
  QVERIFY2(c.lastError().isEmpty(), qPrintable(c.lastError()));
  QVERIFY(c.morph()->byIndex);
  QVERIFY(c.sphere(0) && c.sphere(1) && c.sphere(1)->map.sphere == c.sphere(0)->map.sphere);
  const auto at = [&](const QString& title) {
    return std::find(started.begin(), started.end(), title) - started.begin();
  };
  const auto merging = at(QStringLiteral("Merging the two maps")), correspondence = at(QStringLiteral("Feature correspondence"));
  QVERIFY2(merging < correspondence && correspondence < static_cast<long>(started.size()),
           qPrintable(QStringList(started.begin(), started.end()).join(", ")));
}

void GuiFreshnessTest::editsWhileStagesRunNeverShowStaleResults() {
  ui::PipelineController c;
  const QString featureMap = QStringLiteral("Inter-surface map"), merging = QStringLiteral("Merging the two maps");
  const QString mapB = QStringLiteral("Sphere map of B"), correspondence = QStringLiteral("Feature correspondence");
  const std::vector<Edit> edits = {
      {featureMap, [](ui::PipelineController& pc) {
         core::FeaturePairs p = *pc.pairs();
         p.pairs.at(0).b = (p.pairs[0].b + 37) % pc.model(1)->mesh.vertexCount();  // a pair edited
         pc.setPairs(p);
       }, "edit a pair while the feature map runs"},
      {merging, [](ui::PipelineController& pc) {
         auto o = pc.options();
         o.map = core::InterSurfaceMethod::Thesis;  // the thesis's map, whose ε the last edit changes
         o.featureEpsilonDeg = 2;
         pc.setOptions(o);
       }, "switch to the thesis's map while the merge runs"},
      {merging, [](ui::PipelineController& pc) {
         auto o = pc.options();
         o.features = false;
         pc.setOptions(o);
       }, "features off while the merge runs"},
      {mapB, [](ui::PipelineController& pc) {
         auto o = pc.options();
         o.features = true;
         pc.setOptions(o);
       }, "features on while B is mapped"},
      {QString(), [](ui::PipelineController& pc) { pc.loadModel(1, sample("cow.off")); }, "replace B while any stage runs"},
      {correspondence, [](ui::PipelineController& pc) {
         auto o = pc.options();
         o.featureEpsilonDeg = 1;
         pc.setOptions(o);
       }, "change the feature epsilon while the correspondence runs"},
  };
  std::size_t next = 0;
  QStringList log;
  connect(&c, &ui::PipelineController::stageStarted, this, [&](const QString& stage) {
    if (next >= edits.size() || stage.startsWith(QStringLiteral("Loading"))) return;
    if (!edits[next].when.isEmpty() && stage != edits[next].when) return;
    log << edits[next].what + QStringLiteral(" (during: ") + stage + QStringLiteral(")");
    edits[next++].apply(c);
  });
  // What was shown as current, with the inputs of that moment (one entry per result object).
  std::map<const void*, core::PipelineInputs> currentMorphs, currentFeatureMaps;
  auto observe = [&] {
    if (c.isBusy() && !c.model(0)) return;
    if (c.morph() && c.isCurrent(ui::Stage::Morph) && !currentMorphs.count(c.morph().get()))
      currentMorphs.emplace(c.morph().get(), inputsNow(c));
    if (c.featureMap() && c.isCurrent(ui::Stage::FeatureMap) && !currentFeatureMaps.count(c.featureMap().get()))
      currentFeatureMaps.emplace(c.featureMap().get(), inputsNow(c));
  };
  std::vector<std::shared_ptr<const ui::MorphState>> morphs;  // kept alive so the addresses stay unique
  std::vector<std::shared_ptr<const core::InterSurfaceMapResult>> maps;
  connect(&c, &ui::PipelineController::resultsChanged, this, [&](ui::Stage) {
    observe();
    if (c.morph()) morphs.push_back(c.morph());
    if (c.featureMap()) maps.push_back(c.featureMap());
  });
  connect(&c, &ui::PipelineController::stageStarted, this, [&](const QString&) { observe(); });
  connect(&c, &ui::PipelineController::idle, this, observe);

  c.loadModel(0, sample("cactus.off"));
  c.loadModel(1, sample("hand.off"));
  // (A wait, not a speed check: under the sanitizer on a slower 2-core machine the whole test took
  // 242 s; ctest's 900 s still bounds it.)
  QTRY_VERIFY_WITH_TIMEOUT(next == edits.size() && !c.isBusy() && c.morph() && c.isCurrent(ui::Stage::Morph),
                           600000);
  for (const QString& line : log) qInfo("%s", qPrintable(line));
  QVERIFY2(c.lastError().isEmpty(), qPrintable(c.lastError()));
  QCOMPARE(c.model(1)->mesh.vertexCount(), test::loadSample("cow.off").vertexCount());
  QVERIFY(c.options().features && c.options().featureEpsilonDeg == 1);
  qInfo("%zu morphs and %zu feature maps were shown as current", currentMorphs.size(), currentFeatureMaps.size());
  QVERIFY(currentMorphs.size() >= 2);  // the merge after "features on", then the final one
  QVERIFY(currentMorphs.count(c.morph().get()));  // the final one is checked below too

  for (const auto& [morph, inputs] : currentMorphs) {
    const auto* state = static_cast<const ui::MorphState*>(morph);
    core::Pipeline fresh(inputs, std::make_shared<core::PipelineStore>());
    QCOMPARE(fresh.run(core::StageId::Merge, core::nullProgress()).status, core::Status::Ok);
    const core::MergedMesh& expected = fresh.merge(core::nullProgress())->merged;
    QVERIFY(state->merge.merged.F == expected.F);
    QVERIFY(state->merge.merged.VA == expected.VA);
    QVERIFY(state->merge.merged.VB == expected.VB);
    const auto inter = fresh.interSurfaceMap(core::nullProgress());
    QCOMPARE(state->featureMapUsed, inter->featureMapUsed || inter->lowDistortionUsed);
  }
  for (const auto& [map, inputs] : currentFeatureMaps) {
    core::Pipeline fresh(inputs, std::make_shared<core::PipelineStore>());
    QCOMPARE(fresh.run(core::StageId::InterSurfaceMap, core::nullProgress()).status, core::Status::Ok);
    const auto* shown = static_cast<const core::InterSurfaceMapResult*>(map);
    QVERIFY(shown->sphereB == fresh.interSurfaceMap(core::nullProgress())->sphereB);
    QVERIFY(shown->sphereA == fresh.interSurfaceMap(core::nullProgress())->sphereA);
  }
}

SPHEREMORPH_GUI_TEST_MAIN(GuiFreshnessTest)
#include "gui_test_freshness.moc"
