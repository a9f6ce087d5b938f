// Structure search (issue 15): a synthetic flight from a known 2-pole closed loop with 5 mm
// noise (fixed seed) has the search propose "2 poles, no zero"; on the course's flights with
// cross-validation it ranks by leave-one-flight-out and proposes a gain-independent structure.
#include "core/common/error.h"
#include "core/ident/structure_search.h"
#include "core/lti/time_response.h"
#include "ident_test_flights.h"
#include "testutils.h"

#include <QtTest>

using namespace ardrone;

namespace {

using identtest::kTs;
using identtest::kWindowStart; // the second step (15 s) inside the window
constexpr double kEnd = identtest::kWindowEnd;

/// h = wn^2 / (s^2 + 2 zeta wn s + wn^2) h_ref, wn 2.5 rad/s, zeta 0.5; steps 1 m at 5 s and
/// +0.5 m at 15 s, sampled at Ts, plus white noise.
io::FlightRecord twoPoleFlight(unsigned seed)
{
    const lti::TransferFunction loop{lti::Polynomial{6.25}, lti::Polynomial{1.0, 2.5, 6.25}};
    io::FlightRecord record;
    record.sourcePath = "synthetic two-pole flight";
    std::vector<double> reference;
    for (int k = 0; k * kTs <= kEnd + 1e-9; ++k) {
        record.time.push_back(k * kTs);
        reference.push_back((k * kTs >= 5.0 ? 1.0 : 0.0) + (k * kTs >= 15.0 ? 0.5 : 0.0));
    }
    record.height = lti::lsim(loop, record.time, reference).output;
    identtest::addNoise(record.height, seed);
    return record;
}

const std::vector<sim::HoverStep> kSteps = {{5.0, 1.0}, {15.0, 0.5}};

} // namespace

class TestStructureSearch : public QObject {
    Q_OBJECT
private slots:
    void syntheticTwoPoleLoopIsFound()
    {
        const io::FlightRecord record = twoPoleFlight(20261218);
        ident::StructureSearchRequest request;
        request.flights = {ident::prepareFlight(record, 1.0, kSteps, kWindowStart, kEnd)};
        request.heldOutSteps = {ident::heldOutStep(record, 1.0, kSteps, kWindowStart)};
        const ident::StructureSearchResult result = ident::searchStructures(request);
        QCOMPARE(result.validationBasis, std::string("held-out step"));
        QCOMPARE(result.candidates.size(), ident::defaultSearchCandidates().size());
        QVERIFY2(result.proposed >= 0, result.proposal.c_str());
        const ident::SearchCandidate& proposed = result.candidates[std::size_t(result.proposed)];
        QVERIFY2(proposed.name == "tf:2,0", result.proposal.c_str());
        QCOMPARE(proposed.description, std::string("2 poles, no zero"));
        // The truth predicts its held-out step to the noise: above 97 % here.
        QVERIFY(*proposed.heldOutStepFit > 97.0);
        QVERIFY(proposed.warnings.empty());
    }

    void heldOutStepNeedsSamplesBeforeTheWindow()
    {
        const io::FlightRecord record = twoPoleFlight(1);
        QVERIFY_THROWS_EXCEPTION(InputError, ident::heldOutStep(record, 1.0, kSteps, 5.2));
    }

    void describesStructuresInWords()
    {
        QCOMPARE(ident::describeStructure(ident::parseStructure("tf:2,0,delay")),
                 std::string("2 poles, no zero, delay"));
        QCOMPARE(ident::describeStructure(ident::parseStructure("tf:1,1")),
                 std::string("1 pole, 1 zero"));
        QCOMPARE(ident::describeStructure(ident::parseStructure("inner-loop:zero,limit")),
                 std::string("inner loop K/(s (tau s + 1)), a zero, a speed limit, delay"));
    }

    void realFlightsRankByLeaveOneFlightOut()
    {
        ARDRONE_REQUIRE_REAL_FLIGHTS();
        ident::StructureSearchRequest request;
        request.flights = identtest::realFlights();
        request.crossValidate = true;
        request.candidates = {ident::parseStructure("tf:2,0"), ident::parseStructure("inner-loop"),
                              ident::parseStructure("inner-loop:lag2")};
        const ident::StructureSearchResult result = ident::searchStructures(request);
        QCOMPARE(result.validationBasis, std::string("leave-one-flight-out"));
        // A per-flight transfer function cannot predict another gain's flight: not ranked.
        QVERIFY(!result.candidates.back().validationFit);
        QCOMPARE(result.candidates.back().name, std::string("tf:2,0"));
        // lag2's two lags are not told apart (std > value): the proposal is inner-loop.
        QVERIFY2(result.proposed >= 0, result.proposal.c_str());
        QCOMPARE(result.candidates[std::size_t(result.proposed)].name, std::string("inner-loop"));
    }
};

QTEST_APPLESS_MAIN(TestStructureSearch)
#include "test_structure_search.moc"
