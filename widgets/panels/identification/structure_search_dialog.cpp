// core headers before any Qt header (see flight_files.h).
#include "core/common/format.h"
#include "core/ident/structure_search.h"

#include "widgets/common/number_text.h"
#include "widgets/common/table_cells.h"
#include "widgets/panels/identification/identification_structures.h"
#include "widgets/panels/identification/structure_search_dialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace ardrone::widgets {

namespace {

enum Column {
    StructureColumn,
    ParametersColumn,
    FitColumn,
    ValidationColumn,
    AiccColumn,
    WarningsColumn,
    ColumnCount
};

QTableWidgetItem* cell(const QString& text, Qt::Alignment alignment = Qt::AlignRight)
{
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(alignment | Qt::AlignVCenter);
    item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
    return item;
}

QString optionalPercent(const std::optional<double>& value)
{
    return value ? percentText(*value) : QStringLiteral("—");
}

void fillRow(QTableWidget* table, int row, const ident::SearchCandidate& c)
{
    auto* name = cell(structureTitle(c.structure), Qt::AlignLeft);
    name->setData(Qt::UserRole, QString::fromStdString(c.name));
    name->setToolTip(QString::fromStdString(c.name));
    table->setItem(row, StructureColumn, name);
    if (!c.failure.empty()) {
        auto* failed = cell(QObject::tr("fit failed: %1").arg(QString::fromStdString(c.failure)),
                            Qt::AlignLeft);
        table->setItem(row, WarningsColumn, failed);
        return;
    }
    table->setItem(row, ParametersColumn, cell(QString::number(c.freeParameters)));
    table->setItem(row, FitColumn, cell(percentText(c.estimationFitPercent)));
    table->setItem(row, ValidationColumn, cell(optionalPercent(c.validationFit)));
    table->setItem(row, AiccColumn, cell(QString::fromStdString(formatNumber(c.aicc, 6))));
    QStringList messages;
    for (const ident::FitWarning& w : c.warnings)
        messages << QString::fromStdString(w.message);
    auto* warnings = cell(messages.isEmpty() ? QStringLiteral("0")
                                             : QStringLiteral("⚠ %1").arg(messages.size()));
    warnings->setToolTip(messages.join(QLatin1Char('\n')));
    table->setItem(row, WarningsColumn, warnings);
}

} // namespace

StructureSearchDialog::StructureSearchDialog(const ident::StructureSearchResult& result,
                                             QWidget* parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Structure search"));
    auto* layout = new QVBoxLayout(this);
    auto* proposal = new QLabel(QString::fromStdString(result.proposal), this);
    proposal->setObjectName(QStringLiteral("structureSearchProposal"));
    proposal->setWordWrap(true);
    layout->addWidget(proposal);
    m_table = new QTableWidget(int(result.candidates.size()), ColumnCount, this);
    m_table->setObjectName(QStringLiteral("structureSearchTable"));
    m_table->setHorizontalHeaderLabels(
        {tr("Structure"), tr("k"), tr("Fit [%]"),
         tr("%1 fit [%]").arg(QString::fromStdString(result.validationBasis)), tr("AICc"),
         tr("Warnings")});
    m_table->horizontalHeaderItem(ParametersColumn)
        ->setToolTip(tr("Model parameters of all the flights' models"));
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->verticalHeader()->setVisible(false);
    for (int row = 0; row < int(result.candidates.size()); ++row)
        fillRow(m_table, row, result.candidates[std::size_t(row)]);
    m_table->resizeColumnsToContents();
    m_table->horizontalHeader()->setSectionResizeMode(StructureColumn, QHeaderView::Stretch);
    elideCellsWithToolTips(m_table);
    if (result.proposed >= 0)
        m_table->selectRow(result.proposed);
    layout->addWidget(m_table, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    QPushButton* use =
        buttons->addButton(tr("Use selected structure"), QDialogButtonBox::AcceptRole);
    use->setObjectName(QStringLiteral("useStructure"));
    use->setEnabled(result.proposed >= 0);
    connect(m_table, &QTableWidget::itemSelectionChanged, use,
            [this, use] { use->setEnabled(!chosenStructure().isEmpty()); });
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(820, 560);
}

QString chooseStructure(const ident::StructureSearchResult& result, QWidget* parent)
{
    StructureSearchDialog dialog(result, parent);
    return dialog.exec() == QDialog::Accepted ? dialog.chosenStructure() : QString();
}

QString StructureSearchDialog::chosenStructure() const
{
    const QList<QTableWidgetItem*> selected = m_table->selectedItems();
    for (QTableWidgetItem* item : selected)
        if (item->column() == StructureColumn)
            return item->data(Qt::UserRole).toString();
    return {};
}

} // namespace ardrone::widgets
