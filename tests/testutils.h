#pragma once
/// \file Tolerance helpers for Qt Test: never compare doubles with a bare QCOMPARE.
#include <QtTest/QtTest>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace testutils {

/// |actual - expected| <= absTol + relTol * |expected|; NaN never matches (unless both NaN).
inline bool near(double actual, double expected, double absTol, double relTol = 0.0)
{
    if (std::isnan(actual) || std::isnan(expected))
        return std::isnan(actual) && std::isnan(expected);
    if (std::isinf(actual) || std::isinf(expected))
        return actual == expected;
    return std::abs(actual - expected) <= absTol + relTol * std::abs(expected);
}

inline std::string describe(double actual, double expected, double absTol, double relTol)
{
    std::ostringstream text;
    text.precision(17);
    text << "actual " << actual << ", expected " << expected << ", difference "
         << (actual - expected) << " (abs tol " << absTol << ", rel tol " << relTol << ")";
    return text.str();
}

template <typename A, typename B>
bool matricesNear(const Eigen::MatrixBase<A>& actual, const Eigen::MatrixBase<B>& expected,
                  double absTol, std::string* why)
{
    if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
        std::ostringstream text;
        text << "size " << actual.rows() << "x" << actual.cols() << ", expected " << expected.rows()
             << "x" << expected.cols();
        *why = text.str();
        return false;
    }
    for (Eigen::Index i = 0; i < actual.rows(); ++i)
        for (Eigen::Index j = 0; j < actual.cols(); ++j)
            if (!near(double(actual(i, j)), double(expected(i, j)), absTol)) {
                std::ostringstream text;
                text.precision(17);
                text << "element (" << i << "," << j
                     << "): " << describe(double(actual(i, j)), double(expected(i, j)), absTol, 0.0)
                     << "\nactual =\n"
                     << actual << "\nexpected =\n"
                     << expected;
                *why = text.str();
                return false;
            }
    return true;
}

/// NRMSE fit 100 (1 - ||measured - predicted|| / ||measured - mean||) [%], written out here so
/// the tests do not check the product's fits with the product's formula.
inline double fitPercent(const std::vector<double>& measured, const std::vector<double>& predicted)
{
    double mean = 0.0;
    for (double v : measured)
        mean += v / double(measured.size());
    double spread = 0.0, left = 0.0;
    for (std::size_t i = 0; i < measured.size(); ++i) {
        spread += (measured[i] - mean) * (measured[i] - mean);
        left += (measured[i] - predicted[i]) * (measured[i] - predicted[i]);
    }
    return 100.0 * (1.0 - std::sqrt(left / spread));
}

/// The four real flights of the handout's Table 1 (../shared/flight-data/README.md).
inline const char* const kRealFlightFiles[] = {"height_step_0_5_1_0.mat", "height_step_1_0_0_5.mat",
                                               "height_step_2_4_0_25.mat",
                                               "height_step_3_2_0_2.mat"};

#ifdef ARDRONE_FLIGHT_DATA_DIR
/// The shared flight-data folder: $ARDRONE_FLIGHT_DATA_DIR if set, else the configured one.
inline std::string realFlightDirectory()
{
    return qEnvironmentVariable("ARDRONE_FLIGHT_DATA_DIR", QStringLiteral(ARDRONE_FLIGHT_DATA_DIR))
        .toStdString();
}

/// Path of one file of the shared flight-data folder.
inline std::string realFlightPath(const std::string& file)
{
    return realFlightDirectory() + "/" + file;
}

/// True when all four real flights are readable.
inline bool realFlightsPresent()
{
    for (const char* file : kRealFlightFiles)
        if (!std::ifstream(realFlightPath(file)).good())
            return false;
    return true;
}
#endif

/// CI=true: a missing prerequisite is a failure there, a skip on a developer's machine.
inline bool runningInCi()
{
    return qgetenv("CI") == "true";
}

#ifdef ARDRONE_TEST_FIXTURES_DIR
/// A committed reference file of tests/fixtures, parsed (QFAIL-free: throws on a missing file).
inline nlohmann::json readFixture(const std::string& name)
{
    std::ifstream in(std::string(ARDRONE_TEST_FIXTURES_DIR) + "/" + name);
    if (!in)
        throw std::runtime_error("missing fixture tests/fixtures/" + name);
    return nlohmann::json::parse(in);
}
#endif

} // namespace testutils

/// In a test function: without the four real flights, QFAIL under CI=true, QSKIP otherwise,
/// naming the folder. Every test on the real flights starts with it.
#define ARDRONE_REQUIRE_REAL_FLIGHTS()                                                             \
    do {                                                                                           \
        if (!testutils::realFlightsPresent()) {                                                    \
            const std::string ardroneWhy = "the real flights are not in " +                        \
                                           testutils::realFlightDirectory() +                      \
                                           " (../shared/flight-data is absent)";                   \
            if (testutils::runningInCi())                                                          \
                QFAIL(ardroneWhy.c_str());                                                         \
            QSKIP(ardroneWhy.c_str());                                                             \
        }                                                                                          \
    } while (false)

/// Scalar comparison with an absolute tolerance.
#define ARDRONE_COMPARE_NEAR(actual, expected, absTol)                                             \
    QVERIFY2(testutils::near((actual), (expected), (absTol)),                                      \
             testutils::describe((actual), (expected), (absTol), 0.0).c_str())

/// Scalar comparison with absolute and relative tolerances.
#define ARDRONE_COMPARE_REL(actual, expected, absTol, relTol)                                      \
    QVERIFY2(testutils::near((actual), (expected), (absTol), (relTol)),                            \
             testutils::describe((actual), (expected), (absTol), (relTol)).c_str())

/// Element-wise matrix comparison with an absolute tolerance (sizes must match).
#define ARDRONE_COMPARE_MATRIX(actual, expected, absTol)                                           \
    do {                                                                                           \
        std::string ardroneWhy;                                                                    \
        QVERIFY2(testutils::matricesNear((actual), (expected), (absTol), &ardroneWhy),             \
                 ardroneWhy.c_str());                                                              \
    } while (false)

/// Complex comparison with an absolute tolerance on the modulus of the difference.
#define ARDRONE_COMPARE_COMPLEX(actual, expected, absTol)                                          \
    QVERIFY2(std::abs(std::complex<double>(actual) - std::complex<double>(expected)) <= (absTol),  \
             (testutils::describe(std::complex<double>(actual).real(),                             \
                                  std::complex<double>(expected).real(), (absTol), 0.0) +          \
              " (real part); imag actual " + std::to_string(std::complex<double>(actual).imag()) + \
              " expected " + std::to_string(std::complex<double>(expected).imag()))                \
                 .c_str())
