#include "ui/model_panel.h"

#include "core/mesh/repair.h"

#include "ui/pipeline_controller.h"

#include <QCheckBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace spheremorph::ui {

namespace {

QString yesNo(bool b) { return b ? ModelPanel::tr("yes") : ModelPanel::tr("no"); }

QString htmlList(const std::vector<std::string>& items, const char* color) {
  QString out;
  for (const auto& s : items)
    out += QStringLiteral("<li style='color:%1'>%2</li>").arg(QLatin1String(color), QString::fromStdString(s).toHtmlEscaped());
  return out.isEmpty() ? out : QStringLiteral("<ul style='margin:0'>") + out + QStringLiteral("</ul>");
}

} // namespace

QString reportHtml(const ModelState& s) {
  const auto& r = s.report;
  QString html = QStringLiteral("<b>%1</b>").arg(QFileInfo(s.path).fileName().toHtmlEscaped());
  if (!s.format.isEmpty()) html += QStringLiteral(" (%1)").arg(s.format.toUpper());
  html += QStringLiteral("<br>");
  html += ModelPanel::tr("%1 vertices, %2 faces, %3 edges").arg(r.vertices).arg(r.faces).arg(r.edges) + QStringLiteral("<br>");
  html += ModelPanel::tr("components: %1, boundary loops: %2").arg(r.components).arg(r.boundaryLoops) + QStringLiteral("<br>");
  html += ModelPanel::tr("Euler characteristic: %1, genus: %2").arg(r.euler).arg(r.genus >= 0 ? QString::number(r.genus) : ModelPanel::tr("undefined")) +
          QStringLiteral("<br>");
  html += ModelPanel::tr("closed: %1, manifold: %2, oriented: %3").arg(yesNo(r.closed), yesNo(r.manifold), yesNo(r.consistentlyOriented)) +
          QStringLiteral("<br>");
  if (morphable(r))
    html += QStringLiteral("<span style='color:#2a8a2a'><b>%1</b></span>").arg(ModelPanel::tr("Ready: a closed genus-0 surface."));
  else
    html += QStringLiteral("<span style='color:#c03030'><b>%1</b></span>")
                .arg(QString::fromStdString(core::morphabilityProblem(r)).toHtmlEscaped());
  html += htmlList(r.problems, "#c03030");
  if (!s.loadNotes.empty()) html += QStringLiteral("<br>") + ModelPanel::tr("Loader:") + htmlList(s.loadNotes, "#666666");
  if (s.repaired) {
    html += QStringLiteral("<br>") + ModelPanel::tr("Repairs made:");
    html += s.repairs.empty() ? QStringLiteral(" ") + ModelPanel::tr("none needed") : htmlList(s.repairs, "#2a6aa0");
  }
  return html;
}

ModelPanel::ModelPanel(int slot, QWidget* parent) : QWidget(parent), slot_(slot) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  auto* header = new QHBoxLayout;
  title_ = new QLabel(QStringLiteral("<b>%1</b>").arg(slot == 0 ? tr("Model A") : tr("Model B")));
  header->addWidget(title_);
  header->addStretch();
  auto* open = new QPushButton(tr("Open…"));
  open->setObjectName(slot == 0 ? QStringLiteral("openA") : QStringLiteral("openB"));
  header->addWidget(open);
  layout->addLayout(header);
  report_ = new QLabel(tr("No model loaded. Use File → Open or drop a file on the window."));
  report_->setWordWrap(true);
  report_->setTextFormat(Qt::RichText);
  report_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  report_->setObjectName(QStringLiteral("report"));
  layout->addWidget(report_);
  largestOnly_ = new QCheckBox(tr("Keep only the largest component"));
  largestOnly_->setVisible(false);
  layout->addWidget(largestOnly_);
  repair_ = new QPushButton(tr("Repair"));
  repair_->setObjectName(QStringLiteral("repair"));
  repair_->setToolTip(tr("Weld coincident vertices, drop degenerate and duplicate faces, orient outward and fill holes"));
  repair_->setVisible(false);
  layout->addWidget(repair_);
  layout->addStretch();
  connect(open, &QPushButton::clicked, this, [this] { emit openRequested(slot_); });
  connect(repair_, &QPushButton::clicked, this, [this] {
    core::RepairOptions options;
    options.keepLargestComponent = largestOnly_->isChecked();
    emit repairRequested(slot_, options);
  });
}

void ModelPanel::setModel(const std::shared_ptr<const ModelState>& state) {
  if (!state) return;
  report_->setText(reportHtml(*state));
  const bool offer = core::repairMayHelp(state->report);
  repair_->setVisible(offer);
  largestOnly_->setVisible(offer && state->report.components > 1);
  largestOnly_->setChecked(false);
}

void ModelPanel::setError(const QString& message) {
  report_->setText(QStringLiteral("<span style='color:#c03030'><b>%1</b></span><br>%2")
                       .arg(tr("This model cannot be used."), message.toHtmlEscaped()));
  repair_->setVisible(false);
  largestOnly_->setVisible(false);
}

QString ModelPanel::reportText() const { return report_->text(); }

} // namespace spheremorph::ui
