// "One drone for all gains?" (issue 15): the chi-square tail against closed forms, and the Wald
// test of equal inner-loop parameters rejecting two synthetic flights made with different inner
// loops and accepting two made with the same one (fixed seeds).
#include "core/common/error.h"
#include "core/ident/parameter_equality.h"
#include "ident_test_flights.h"
#include "testutils.h"

#include <QtTest>

#include <cmath>

using namespace ardrone;

namespace {

ident::GreyBoxModel innerLoop(double gain, double lag)
{
    return ident::makeGreyBoxModel("inner-loop", {{"K", gain}, {"tau", lag}}, 0.26);
}

ident::EqualityRequest twoFlights(const ident::GreyBoxModel& first,
                                  const ident::GreyBoxModel& second)
{
    ident::EqualityRequest request;
    request.identification.structure = ident::parseStructure("inner-loop");
    request.identification.flights = {identtest::simulatedFlight(first, 1.0, 0.5, 0.26, 11),
                                      identtest::simulatedFlight(second, 2.4, 0.25, 0.26, 12)};
    return request;
}

} // namespace

class TestParameterEquality : public QObject {
    Q_OBJECT
private slots:
    void chiSquareTailMatchesClosedForms()
    {
        // chi^2(2): P(X > x) = exp(-x/2); chi^2(1): P(X > 3.841459) = 0.05 (tables);
        // chi^2(10): P(X > 18.307038) = 0.05.
        ARDRONE_COMPARE_NEAR(ident::chiSquareSurvival(4.0, 2), std::exp(-2.0), 1e-12);
        ARDRONE_COMPARE_NEAR(ident::chiSquareSurvival(0.5, 2), std::exp(-0.25), 1e-12);
        ARDRONE_COMPARE_NEAR(ident::chiSquareSurvival(3.841459, 1), 0.05, 1e-7);
        ARDRONE_COMPARE_NEAR(ident::chiSquareSurvival(18.307038, 10), 0.05, 1e-7);
        ARDRONE_COMPARE_NEAR(ident::chiSquareSurvival(0.0, 3), 1.0, 0.0);
        ARDRONE_COMPARE_NEAR(ident::twoSidedNormalQuantile(0.95), 1.959964, 1e-6);
        QVERIFY_THROWS_EXCEPTION(InputError, ident::chiSquareSurvival(1.0, 0));
    }

    void differentInnerLoopsAreTold()
    {
        const ident::EqualityResult r =
            ident::testParameterEquality(twoFlights(innerLoop(0.885, 0.172), innerLoop(0.6, 0.3)));
        QVERIFY2(!r.equal, r.summary.c_str());
        QVERIFY(r.pValue < 1e-6);
        QCOMPARE(r.degreesOfFreedom, 3); // K, tau, delay over 2 flights
        bool gainDiffers = false;
        for (const ident::ParameterSpread& p : r.parameters)
            if (p.name == "K") {
                gainDiffers = p.differs;
                // Each flight's interval holds its own truth.
                QVERIFY(p.intervals[0].first < 0.885 && 0.885 < p.intervals[0].second);
                QVERIFY(p.intervals[1].first < 0.6 && 0.6 < p.intervals[1].second);
            }
        QVERIFY(gainDiffers);
    }

    void oneInnerLoopIsAccepted()
    {
        const ident::EqualityResult r = ident::testParameterEquality(
            twoFlights(innerLoop(0.885, 0.172), innerLoop(0.885, 0.172)));
        QVERIFY2(r.equal, r.summary.c_str());
        for (const ident::ParameterSpread& p : r.parameters)
            QVERIFY2(!p.differs, p.name.c_str());
    }

    void refusesWhatItCannotTest()
    {
        ident::EqualityRequest request = twoFlights(innerLoop(0.885, 0.172), innerLoop(0.6, 0.3));
        request.identification.structure = ident::parseStructure("tf:2,0");
        QVERIFY_THROWS_EXCEPTION(InputError, ident::testParameterEquality(request));
        request.identification.structure = ident::parseStructure("inner-loop");
        request.identification.flights.pop_back();
        QVERIFY_THROWS_EXCEPTION(InputError, ident::testParameterEquality(request));
    }
};

QTEST_APPLESS_MAIN(TestParameterEquality)
#include "test_parameter_equality.moc"
