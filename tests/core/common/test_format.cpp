// The rounding counterparts of the formatters: the number a field holds after the workbench
// put a computed value there is the number the text shows.
#include "core/common/format.h"
#include "testutils.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace ardrone;

class TestFormat : public QObject {
    Q_OBJECT
private slots:
    void roundsToSignificantDigits()
    {
        // Exactly the double nearest to the printed number (the field's text reads it back).
        ARDRONE_COMPARE_NEAR(roundToSignificant(4.4110275689223055, 4), 4.411, 0.0);
        ARDRONE_COMPARE_NEAR(roundToSignificant(0.00123456, 3), 0.00123, 1e-18);
        ARDRONE_COMPARE_NEAR(roundToSignificant(-98765.0, 2), -99000.0, 1e-9);
        ARDRONE_COMPARE_NEAR(roundToSignificant(0.0, 4), 0.0, 0.0);
        QVERIFY(std::isnan(roundToSignificant(std::numeric_limits<double>::quiet_NaN(), 4)));
        ARDRONE_COMPARE_NEAR(roundToSignificant(5.643123, 4), 5.643, 0.0);
    }

    void roundsToDecimals()
    {
        ARDRONE_COMPARE_NEAR(roundToDecimals(37.434999999999995, 3), 37.435, 0.0);
        ARDRONE_COMPARE_NEAR(roundToDecimals(27.108352745424295, 3), 27.108, 0.0);
        ARDRONE_COMPARE_NEAR(roundToDecimals(-0.0004, 3), 0.0, 0.0);
        QVERIFY(std::isinf(roundToDecimals(std::numeric_limits<double>::infinity(), 3)));
    }
};

QTEST_GUILESS_MAIN(TestFormat)
#include "test_format.moc"
