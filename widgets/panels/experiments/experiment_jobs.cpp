// core headers before any Qt header (see flight_files.h).
#include "core/experiment/flight_comparison.h"
#include "core/experiment/step_experiments.h"
#include "core/sim/nonlinear_plant.h"

#include "widgets/panels/experiments/experiment_jobs.h"

#include <cmath>

namespace ardrone::widgets {

namespace {

bool sameSteps(const std::vector<sim::HoverStep>& a, const std::vector<sim::HoverStep>& b)
{
    constexpr double kTolerance = 1e-9;
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::abs(a[i].time - b[i].time) > kTolerance ||
            std::abs(a[i].amplitude - b[i].amplitude) > kTolerance)
            return false;
    return true;
}

} // namespace

PlantChoice choosePlant(const QString& name, double mass, double kd)
{
    PlantChoice choice;
    if (name == QLatin1String("scheme1")) {
        choice.plant = sim::scheme1Plant(kd, mass);
    } else if (name == QLatin1String("scheme2")) {
        choice.plant = sim::scheme2Plant(mass);
        choice.controllerKd = kd;
    } else if (name == QLatin1String("nonlinear")) {
        sim::NonlinearHoverOptions options;
        options.parameters.mass = mass;
        options.kdOverMass = kd / mass;
        choice.plant = sim::nonlinearPlant(options);
    }
    return choice;
}

std::shared_ptr<const LoadedFlight> matchingFlight(double kp,
                                                   const std::vector<sim::HoverStep>& steps)
{
    constexpr double kGainTolerance = 1e-9;
    for (const auto& flight : FlightLibrary::instance().flights())
        if (flight->experimentKnown && std::abs(flight->kp - kp) < kGainTolerance &&
            sameSteps(flight->steps, steps))
            return flight;
    return nullptr;
}

sim::HoverExperiment experimentFor(const ExperimentJob& job, const PlantChoice& plant)
{
    sim::HoverExperiment exp;
    exp.kp = job.kp;
    exp.kd = plant.controllerKd;
    exp.steps = job.steps;
    exp.duration = experiment::kDefaultDuration;
    exp.plant = plant.plant;
    const double lastStep = job.steps.back().time;
    if (lastStep + experiment::kSteadyStateSpan > exp.duration)
        exp.duration = lastStep + experiment::kDefaultDuration - experiment::kSecondStepTime;
    return exp;
}

} // namespace ardrone::widgets
