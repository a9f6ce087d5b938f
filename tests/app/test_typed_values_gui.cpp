// Typed values are sacred (issue 23): into every numeric field of every panel (the Live drone
// panel is tested on its own) the values 3.25, 2.45, 5.75, 0.001, 1e-6, 10000 and "3,2" are typed
// key by key and committed with Enter; then the session's model (the workspace the window would
// save) is read back. A value is either kept exactly as typed, in every setting it feeds (k_d
// in both panels that share it), or refused with a message beside the field and nothing changed:
// never rounded, clamped or half-typed. "3,2" is 3.2 in a comma locale and no number in the C one.
#include "main_window_testing.h"
#include "testutils.h"

#include "widgets/common/number_field.h"
#include "widgets/common/parameter_form.h"
#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/identification/identification_window.h"
#include "widgets/panels/model/model_panel.h"
#include "widgets/panels/shared/flight_files.h"

#include <QComboBox>
#include <QLineEdit>
#include <QTableWidget>
#include <QTest>

#include <map>

namespace widgets = ardrone::widgets;
namespace io = ardrone::io;
using nlohmann::json;

namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

struct Typed {
    QString text;
    double value;
};

/// The values of the issue, as typed in `locale`.
std::vector<Typed> typedValues(bool commaLocale)
{
    return {{QStringLiteral("3.25"), 3.25},
            {QStringLiteral("2.45"), 2.45},
            {QStringLiteral("5.75"), 5.75},
            {QStringLiteral("0.001"), 0.001},
            {QStringLiteral("1e-6"), 1e-6},
            {QStringLiteral("10000"), 10000.0},
            {QStringLiteral("3,2"), commaLocale ? 3.2 : NAN}};
}

/// Every number of the session's workspace, by its JSON path.
void flatten(const json& value, const std::string& path, std::map<std::string, double>& out)
{
    if (value.is_object()) {
        for (const auto& item : value.items())
            flatten(item.value(), path + "." + item.key(), out);
    } else if (value.is_array()) {
        for (std::size_t i = 0; i < value.size(); ++i)
            flatten(value[i], path + "[" + std::to_string(i) + "]", out);
    } else if (value.is_number()) {
        out[path] = value.get<double>();
    }
}

std::map<std::string, double> sessionNumbers(ardrone::app::MainWindow& window)
{
    io::Workspace w = window.workspace()->collect();
    w.window = {};
    w.identificationResults = nullptr;
    std::map<std::string, double> numbers;
    flatten(io::workspaceToJson(w), "", numbers);
    return numbers;
}

/// The settings that differ, with their new values.
std::map<std::string, double> changes(const std::map<std::string, double>& before,
                                      const std::map<std::string, double>& after)
{
    std::map<std::string, double> changed;
    for (const auto& [path, value] : after) {
        const auto old = before.find(path);
        if (old == before.end() || !(old->second == value))
            changed[path] = value;
    }
    return changed;
}

QString describe(const std::map<std::string, double>& changed)
{
    QStringList parts;
    for (const auto& [path, value] : changed)
        parts << QStringLiteral("%1 = %2").arg(QString::fromStdString(path)).arg(value, 0, 'g', 17);
    return parts.join(QStringLiteral(", "));
}

/// Types `text` into `editor` as a user does: select what is there, type key by key, Enter.
void typeInto(QWidget* editor, QLineEdit* line, const QString& text)
{
    editor->setFocus();
    line->selectAll();
    QTest::keyClicks(line, text);
    QTest::keyClick(line, Qt::Key_Return);
}

/// A field and how to tell that it refused: the message shown beside it.
struct Field {
    QString name;
    QWidget* editor = nullptr;
    QLineEdit* line = nullptr;
    std::function<QString()> refusal;
    std::function<double()> shown; ///< the number the field holds
    /// The model's value of a typed number (the yaw is typed in degrees, kept in radians).
    std::function<double(double)> modelValue = [](double v) { return v; };
};

} // namespace

class TestTypedValues : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void everyFieldKeepsWhatIsTyped_data();
    void everyFieldKeepsWhatIsTyped();
    void customGainCellKeepsWhatIsTyped();
    void slidersNeverRoundTypedValues();

private:
    /// Every numeric field of the panels in the state `setUp` put them in.
    std::vector<Field> fields(ardrone::app::MainWindow& window) const;
};

void TestTypedValues::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    ardrone::app::WorkspaceController::setDialogsEnabled(false);
}

std::vector<Field> TestTypedValues::fields(ardrone::app::MainWindow& window) const
{
    std::vector<Field> list;
    const QList<QWidget*> panels = {window.modelPanel(), window.heightControlPanel(),
                                    window.rootLocusPanel(), window.experimentsPanel(),
                                    window.identificationPanel()};
    for (QWidget* panel : panels)
        for (widgets::NumberSpinBox* box : panel->findChildren<widgets::NumberSpinBox*>()) {
            if (!box->isEnabled() || box->isReadOnly())
                continue;
            Field field;
            field.name =
                box->objectName().isEmpty() ? QStringLiteral("(unnamed field)") : box->objectName();
            field.editor = box;
            field.line = box->findChild<QLineEdit*>();
            const auto* windowBox =
                qobject_cast<widgets::IdentificationWindowBox*>(box->parentWidget());
            field.refusal = [box, windowBox] {
                return box->message() + (windowBox ? windowBox->errorText() : QString());
            };
            field.shown = [box] { return box->number(); };
            if (field.name == QLatin1String("yawDegrees"))
                field.modelValue = [](double degrees) { return degrees / kDegreesPerRadian; };
            list.push_back(field);
        }
    widgets::ParameterForm* form = window.modelPanel()->form();
    for (const char* key : {"mass", "gravity", "arm_length", "torque_coefficient", "jxx", "jyy",
                            "jzz", "jxy", "jxz", "jyz"}) {
        Field field;
        field.name = QStringLiteral("model %1").arg(QLatin1String(key));
        field.line = form->editor(QLatin1String(key));
        field.editor = field.line;
        // The core's refusal may name another field (J not positive definite: on J_xx).
        widgets::ModelPanel* model = window.modelPanel();
        field.refusal = [form, model] {
            return form->hasErrors() ? model->statusText() : QString();
        };
        field.shown = [form, key] { return form->value(QLatin1String(key)).value_or(NAN); };
        list.push_back(field);
    }
    return list;
}

void TestTypedValues::everyFieldKeepsWhatIsTyped_data()
{
    QTest::addColumn<bool>("commaLocale");
    QTest::addColumn<QString>("mode"); // the panels' state that enables the fields
    for (bool comma : {false, true})
        for (const char* mode : {"schemes", "kit"})
            QTest::addRow("%s locale, %s", comma ? "comma" : "C", mode) << comma << mode;
}

void TestTypedValues::everyFieldKeepsWhatIsTyped()
{
    QFETCH(bool, commaLocale);
    QFETCH(QString, mode);
    ARDRONE_REQUIRE_REAL_FLIGHTS(); // the identification window needs a flight
    QLocale::setDefault(commaLocale ? QLocale(QLocale::German, QLocale::Germany) : QLocale::c());
    auto window = testwindow::newWindow();
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QStringList files;
    for (const char* file : testutils::kRealFlightFiles)
        files << QString::fromStdString(testutils::realFlightPath(file));
    QVERIFY(window->experimentsPanel()->loadFlights(files));
    // Kit mode: the kit loop (delay, Pade) and the kit plant; schemes: every field of k_d and m.
    const bool schemes = mode == QLatin1String("schemes");
    io::Workspace start = window->workspace()->collect();
    start.rootLocus.loop = schemes ? "scheme1" : "kit";
    start.experiments.plant = schemes ? "scheme1" : "kit";
    start.rootLocus.overshootRequirement = true;
    start.rootLocus.settlingRequirement = true;
    window->workspace()->apply(start, false);
    start = window->workspace()->collect();

    int accepted = 0, refused = 0;
    for (const Field& field : fields(*window)) {
        for (const Typed& typed : typedValues(commaLocale)) {
            window->workspace()->apply(start, false);
            // The field again after apply (the panels' widgets stay; their values are reset).
            const std::map<std::string, double> before = sessionNumbers(*window);
            typeInto(field.editor, field.line, typed.text);
            const std::map<std::string, double> changed = changes(before, sessionNumbers(*window));
            const QString what = QStringLiteral("%1 <- \"%2\": ").arg(field.name, typed.text);
            if (changed.empty()) {
                // Refused: said beside the field, the field back to the value kept.
                QVERIFY2(!field.refusal().isEmpty(),
                         qPrintable(what + "nothing changed and no message says why"));
                ++refused;
                continue;
            }
            QVERIFY2(!std::isnan(typed.value),
                     qPrintable(what + "no number, yet " + describe(changed)));
            const double expected = field.modelValue(typed.value);
            for (const auto& [path, value] : changed)
                QVERIFY2(testutils::near(value, expected, 0.0),
                         qPrintable(what + "changed " + describe(changed)));
            QVERIFY2(testutils::near(field.shown(), typed.value, 0.0),
                     qPrintable(what + QStringLiteral("the field shows %1").arg(field.shown())));
            QVERIFY2(field.refusal().isEmpty(), qPrintable(what + field.refusal()));
            ++accepted;
        }
    }
    qInfo("%d values kept exactly, %d refused with a message", accepted, refused);
    QVERIFY(accepted > 0 && refused > 0);
    widgets::FlightLibrary::instance().clear();
    QLocale::setDefault(QLocale::c());
}

void TestTypedValues::customGainCellKeepsWhatIsTyped()
{
    for (bool comma : {false, true}) {
        QLocale::setDefault(comma ? QLocale(QLocale::German, QLocale::Germany) : QLocale::c());
        widgets::ExperimentsPanel panel;
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        panel.addCustomExperiment(1.0, QStringLiteral("5:1,15:0.5"));
        QTableWidget* table = panel.customTable();
        for (const Typed& typed : typedValues(comma)) {
            table->setFocus();
            table->setCurrentCell(0, 0);
            table->editItem(table->item(0, 0));
            // The open editor of that cell (the one closed before may still await deletion).
            auto* editor =
                qobject_cast<QLineEdit*>(table->indexWidget(table->model()->index(0, 0)));
            QVERIFY(editor);
            editor->selectAll();
            QTest::keyClicks(editor, typed.text);
            QTest::keyClick(editor, Qt::Key_Return);
            // The delegate commits the editor's text on Return by a queued call.
            QCoreApplication::processEvents();
            panel.runAll();
            const QString what = QStringLiteral("custom k_p <- \"%1\": ").arg(typed.text);
            QCOMPARE(table->item(0, 0)->text(), typed.text); // the cell keeps the text
            const double kept = panel.workspaceState().customExperiments.at(0).kp;
            if (std::isnan(typed.value)) {
                QVERIFY2(testutils::near(kept, 0.0, 0.0), qPrintable(what + "stored"));
                QVERIFY2(panel.warningText().contains(QStringLiteral("Custom 1")),
                         qPrintable(what + panel.warningText()));
                continue;
            }
            QVERIFY2(testutils::near(kept, typed.value, 0.0),
                     qPrintable(what + QString::number(kept, 'g', 17)));
            // Beyond the custom rows' 100 it is refused by name, never clamped to 100.
            const bool inRange = typed.value <= 100.0;
            QCOMPARE(panel.warningText().contains(QStringLiteral("Custom 1: k_p")), !inRange);
        }
    }
    QLocale::setDefault(QLocale::c());
}

void TestTypedValues::slidersNeverRoundTypedValues()
{
    auto window = testwindow::newWindow();
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    window->tabs()->setCurrentIndex(1);
    widgets::HeightControlPanel* height = window->heightControlPanel();
    // 5.6431 sits between two slider positions: the slider follows, the gain stays.
    typeInto(height->kpSpinBox(), height->kpSpinBox()->findChild<QLineEdit*>(),
             QStringLiteral("5.6431"));
    QVERIFY(testutils::near(height->kp(), 5.6431, 0.0));
    QVERIFY(testutils::near(height->kpSpinBox()->number(), 5.6431, 0.0));
    // Tab from k_p lands on k_d (typed digits are not lost on a slider).
    height->kpSpinBox()->setFocus();
    QTest::keyClick(height->kpSpinBox(), Qt::Key_Tab);
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(height->kdSpinBox()));
    window->tabs()->setCurrentIndex(2);
    ardrone::widgets::RootLocusPanel* locus = window->rootLocusPanel();
    auto* kp = locus->findChild<widgets::NumberSpinBox*>(QStringLiteral("kp"));
    QVERIFY(kp);
    typeInto(kp, kp->findChild<QLineEdit*>(), QStringLiteral("3.25"));
    QVERIFY(testutils::near(locus->kp(), 3.25, 0.0));
    QVERIFY(locus->readoutText().startsWith(QStringLiteral("k_p = 3.25\n")));
}

QTEST_MAIN(TestTypedValues)
#include "test_typed_values_gui.moc"
