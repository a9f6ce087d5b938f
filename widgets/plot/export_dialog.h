#pragma once
#include "widgets/plot/plot_types.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace ardrone::widgets {

/// Asks where and at which size to save a figure (PNG, PDF or SVG).
class ExportDialog : public QDialog {
    Q_OBJECT
public:
    ExportDialog(const QString& figureTitle, QSize currentSize, QWidget* parent = nullptr);

    QString filePath() const;
    ExportOptions options() const;
    /// The file name (without suffix) suggested for a figure: "Residual autocorrelation (99 %
    /// band)" -> "residual-autocorrelation-99-band", at most a few words long.
    static QString suggestedBaseName(const QString& figureTitle);

private:
    void browse();
    void formatChanged();
    /// A suffix typed into the path (.png, .pdf, .svg) selects that format.
    void pathEdited();
    void updateOkButton();

    QLineEdit* m_path = nullptr;
    QComboBox* m_format = nullptr;
    QSpinBox* m_width = nullptr;
    QSpinBox* m_height = nullptr;
    QDoubleSpinBox* m_scale = nullptr;
    QCheckBox* m_light = nullptr;
    QWidget* m_okButton = nullptr;
};

} // namespace ardrone::widgets
