#pragma once
/// \file What the Experiments panel simulates: one job per ticked preset or custom row (its gain,
/// steps and the loaded flight of the same experiment), the plant behind the controller, and the
/// experiment of a job on that plant.
#include "core/sim/hover_simulation.h"
#include "widgets/panels/shared/flight_files.h"

#include <QString>

#include <memory>
#include <vector>

namespace ardrone::widgets {

struct ExperimentJob {
    QString label;
    double kp = 0.0; ///< (m/s)/m
    std::vector<sim::HoverStep> steps;
    std::shared_ptr<const LoadedFlight> flight; ///< the flight of this gain and steps, if loaded
    bool table1 = false;                        ///< a Table 1 preset (else a custom row)
    QString shortLabel;                         ///< "Row 3", "Custom 1" (legend entries)
};

/// The plant behind the controller and the controller's derivative gain (scheme 2 only).
struct PlantChoice {
    sim::HoverPlant plant = sim::kitPlant();
    double controllerKd = 0.0; ///< N s/m
};

/// The plant `name` ("kit", "scheme1", "scheme2", "nonlinear") with m [kg] and k_d [N s/m];
/// throws the core's error for a bad m or k_d.
PlantChoice choosePlant(const QString& name, double mass, double kd);

/// The loaded flight of this gain and these steps (from its file name), if any.
std::shared_ptr<const LoadedFlight> matchingFlight(double kp,
                                                   const std::vector<sim::HoverStep>& steps);

/// `job` on `plant` over the default duration, longer when the last step leaves less than the
/// steady-state span after it.
sim::HoverExperiment experimentFor(const ExperimentJob& job, const PlantChoice& plant);

} // namespace ardrone::widgets
