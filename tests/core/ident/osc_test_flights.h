#pragma once
// Synthetic flights of the drone's resonant vertical-speed loop (inner-loop:osc and its second
// mode), written out here without the workbench's simulator, and the comparison with the
// independent Octave fits (tests/fixtures/osc_reference.json): shared by test_greybox_osc and
// test_greybox_mode2.
#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_window.h"
#include "core/ident/identification.h"
#include "core/ident/structure_search.h"
#include "ident_test_flights.h"
#include "testutils.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

namespace osctest {

using namespace ardrone;

inline constexpr double kTwoSigmas = 2.0;

struct OscTruth {
    double K = 0.72, wn = 3.4, zeta = 0.55, delay = 0.03;
    double K2 = 0.0, w2 = 1.0, zeta2 = 1.0; ///< a second mode (inner-loop:osc,mode2), K2 = 0: none
};

/// The emulator's model as the course's flights gave it (data/inner-loop-osc-mode2.json),
/// rounded, with a latency: a second, lightly damped mode below the first.
inline OscTruth twoResonanceTruth()
{
    return OscTruth{0.76, 3.1, 0.48, 0.03, -0.05, 2.67, 0.15}; // K wn zeta delay K2 w2 zeta2
}

/// One flight of the real drone's loop written out here: h' = v1 + v2, v1'' = wn^2 (K w(t - d) -
/// v1) - 2 zeta wn v1', v2'' = w2^2 (K2 w(t - d) - v2) - 2 zeta2 w2 v2' by RK4 at 1 ms, the P
/// controller every 65 ms on the height (held where `stale`), its saturated output held; the record
/// at the controller samples with Gaussian noise of 3 mm rounded to the altimeter's millimetre, and
/// every channel of a stale sample a copy of the one before (as the course's files repeat a stale
/// navdata row). `noiseInTheLoop`: the controller sees the recorded (noisy) height, as on the
/// drone; else the drone's true height.
inline io::FlightRecord oscFlight(const OscTruth& truth, double kp, double step2,
                                  const std::vector<bool>& stale, unsigned seed,
                                  bool noiseInTheLoop = false)
{
    const double dt = 0.001;
    const int perSample = 65, delaySteps = int(std::lround(truth.delay / dt));
    const std::size_t samples = stale.size();
    std::mt19937 generator(seed);
    std::normal_distribution<double> noise(0.0, 0.003), angle(0.0, 0.01);
    io::FlightRecord record;
    record.sourcePath = "osc k_p " + std::to_string(kp);
    record.signalNames = io::labSignalNames();
    record.signalUnits = io::labSignalUnits();
    record.heightColumn = io::kLabHeightColumn;
    record.channels = Eigen::MatrixXd::Zero(Eigen::Index(samples), 9);
    double x[5] = {1.0, 0.0, 0.0, 0.0, 0.0}; // h, v1, v1', v2, v2' at rest at 1 m
    std::vector<double> commands(samples * perSample + std::size_t(delaySteps) + 1, 0.0);
    double measured = 1.0, command = 0.0;
    const auto derivative = [&](const double* s, double w, double* d) {
        d[0] = s[1] + s[3];
        d[1] = s[2];
        d[2] = truth.wn * truth.wn * (truth.K * w - s[1]) - 2.0 * truth.zeta * truth.wn * s[2];
        d[3] = s[4];
        d[4] = truth.w2 * truth.w2 * (truth.K2 * w - s[3]) - 2.0 * truth.zeta2 * truth.w2 * s[4];
    };
    for (std::size_t n = 0; n < samples * perSample; ++n) {
        if (n % perSample == 0) {
            const std::size_t k = n / perSample;
            const double t = double(k) * 0.065;
            record.time.push_back(t);
            const bool repeat = k > 0 && stale[k];
            double h = std::round((x[0] + noise(generator)) * 1000.0) / 1000.0;
            for (Eigen::Index c = 0; c < 9; ++c)
                record.channels(Eigen::Index(k), c) =
                    repeat ? record.channels(Eigen::Index(k - 1), c) : angle(generator);
            if (repeat)
                h = record.height.back();
            record.channels(Eigen::Index(k), io::kLabHeightColumn) = h;
            record.height.push_back(h);
            if (noiseInTheLoop)
                measured = h;
            else if (!repeat)
                measured = x[0];
            const double reference =
                1.0 + (k >= std::size_t(sim::stepSampleIndex(15.0, 0.065)) ? step2 : 0.0);
            command = std::clamp(kp * (reference - measured), -1.0, 1.0);
        }
        commands[n] = command;
        const double w = n >= std::size_t(delaySteps) ? commands[n - std::size_t(delaySteps)] : 0.0;
        double k1[5], k2[5], k3[5], k4[5], s[5];
        derivative(x, w, k1);
        for (int i = 0; i < 5; ++i)
            s[i] = x[i] + 0.5 * dt * k1[i];
        derivative(s, w, k2);
        for (int i = 0; i < 5; ++i)
            s[i] = x[i] + 0.5 * dt * k2[i];
        derivative(s, w, k3);
        for (int i = 0; i < 5; ++i)
            s[i] = x[i] + dt * k3[i];
        derivative(s, w, k4);
        for (int i = 0; i < 5; ++i)
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    return record;
}

/// 4 % of the samples stale at random (fixed seed), and for `freeze` the course's k_p 1.0
/// freeze: 52 samples from 20.02 s (alone: no random one touches it).
inline std::vector<bool> staleMask(std::size_t samples, unsigned seed, bool freeze)
{
    std::mt19937 generator(seed);
    std::bernoulli_distribution repeat(0.04);
    std::vector<bool> stale(samples, false);
    for (std::size_t k = 1; k < samples; ++k)
        stale[k] = repeat(generator) && !(freeze && k >= 300 && k < 370);
    if (freeze)
        for (std::size_t k = 308; k < 308 + 52; ++k)
            stale[k] = true;
    return stale;
}

inline const ident::NamedParameter& param(const ident::GreyBoxResult& r, const std::string& name)
{
    for (const auto& p : r.params)
        if (p.name == name)
            return p;
    throw std::runtime_error("no parameter " + name);
}

inline void verifyWithin(const ident::GreyBoxResult& fit, const std::string& name, double truth,
                         double sigmas)
{
    const ident::NamedParameter& p = param(fit, name);
    qInfo("%s = %.5f +- %.5f (truth %.5f, %.2f sigma)", name.c_str(), p.value, p.std, truth,
          std::abs(p.value - truth) / p.std);
    QVERIFY2(p.std > 0.0 && std::isfinite(p.std), name.c_str());
    QVERIFY2(std::abs(p.value - truth) <= sigmas * p.std,
             (name + ": " + testutils::describe(p.value, truth, sigmas * p.std, 0.0)).c_str());
}

/// The Table 1 gains flown on the synthetic drone `truth` (seeds `seed` on), 4 % stale samples
/// and the course's 52-sample freeze at k_p 1.0, fitted jointly with `structure`.
ident::GreyBoxResult fitSyntheticTable1(bool noiseInTheLoop, unsigned seed = 1000,
                                        const OscTruth& truth = {},
                                        const std::string& structure = "inner-loop:osc")
{
    std::vector<ident::FlightData> flights;
    for (const experiment::Table1Row& row : experiment::table1()) {
        const std::vector<bool> stale = staleMask(462, seed, row.kp == 1.0);
        const io::FlightRecord record =
            oscFlight(truth, row.kp, row.secondStep, stale, seed++, noiseInTheLoop);
        flights.push_back(
            ident::prepareFlight(record, row.kp, {{15.0, row.secondStep}}, 14.8, 30.0));
    }
    if (flights[1].navdata.longestRun != 52 || flights[1].navdata.freezes != 1)
        throw std::runtime_error("the synthetic k_p 1.0 flight lost its freeze");
    ident::GreyBoxRequest request;
    request.structure = structure;
    request.flights = flights;
    return ident::fitGreyBox(request);
}

inline const nlohmann::json& oscReference()
{
    static const nlohmann::json reference = testutils::readFixture("osc_reference.json");
    return reference;
}

/// The joint fit of `request` has every parameter but the delay (at its bound 0 in both) within
/// `sigmas` of its standard deviations of Octave's, and each flight's fit % within 0.2 points.
inline void verifyAgreesWithOctave(const ident::IdentificationRequest& request,
                                   const nlohmann::json& octave, double sigmas = 1.0)
{
    const ident::IdentificationResult r = ident::identify(request);
    for (const ident::NamedParameter& p : r.greyBox->params) {
        if (p.name == "delay")
            continue;
        const char* name = p.name.c_str();
        const double reference = octave[name].get<double>();
        qInfo("%s = %.6f +- %.6f, Octave %.6f (%.2f sigma)", name, p.value, p.std, reference,
              std::abs(p.value - reference) / p.std);
        QVERIFY2(std::abs(p.value - reference) <= sigmas * p.std,
                 testutils::describe(p.value, reference, sigmas * p.std, 0.0).c_str());
    }
    for (std::size_t i = 0; i < r.flights.size(); ++i)
        ARDRONE_COMPARE_NEAR(r.flights[i].fitPercent,
                             octave["flights"][i]["fit_percent"].get<double>(), 0.2);
}

/// The four course flights on the windows `identify` proposes by itself (--window auto), as
/// Octave fitted them (its window ends at the last sample inside the proposed one: checked), in
/// `request` (a void function: the QtTest checks return).
inline void proposedWindowsRequest(const std::string& structure, const nlohmann::json& octave,
                                   ident::IdentificationRequest& request)
{
    request.structure = ident::parseStructure(structure);
    for (std::size_t i = 0; i < std::size(testutils::kRealFlightFiles); ++i) {
        const std::string path = testutils::realFlightPath(testutils::kRealFlightFiles[i]);
        const auto inferred = experiment::inferFromFileName(path);
        const io::FlightRecord record = io::readFlightFile(path);
        const io::FlightWindow w = io::detectFlightWindow(record, inferred->steps.back().time);
        request.flights.push_back(ident::prepareFlight(record, inferred->kp, inferred->steps,
                                                       w.identificationStart, w.identificationEnd));
        ARDRONE_COMPARE_NEAR(request.flights.back().time.back(),
                             octave["flights"][i]["window_end"].get<double>(), 1e-9);
    }
}

/// verifyAgreesWithOctave on the proposed windows, with Octave's fit `fixture` of
/// osc_reference.json.
inline void verifyAgreesOnProposedWindows(const std::string& structure, const std::string& fixture,
                                          double sigmas)
{
    const nlohmann::json& octave = oscReference()[fixture];
    ident::IdentificationRequest request;
    proposedWindowsRequest(structure, octave, request);
    if (QTest::currentTestFailed())
        return;
    verifyAgreesWithOctave(request, octave, sigmas);
}

} // namespace osctest
