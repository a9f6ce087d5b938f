#pragma once
/// \file The emulated drone's vertical dynamics: the one place that advances the height from the
/// gaz command (the emulator's phases, take-off law, landing and free fall stay in
/// DroneEmulator), behind one interface with two plants:
///  - KitVerticalPlant: the kit's identified ssH (devkit.md), from gaz, the onboard
///    vertical-speed reference, to the height, x' = A x + B u, h = C x, u = gaz in [-1, 1];
///  - IdentifiedVerticalPlant: the inner-loop:osc model identified from the course's flights
///    (core/ident/identified_plant.h), with its latency less the emulator's own.
/// Both advance exactly (zero-order hold) in fixed steps.
#include "core/ident/identified_plant.h"

#include <Eigen/Dense>

#include <memory>
#include <optional>

namespace ardrone::emulator {

class VerticalPlant {
public:
    virtual ~VerticalPlant() = default;
    /// On the ground at rest: h = 0, dh/dt = 0, no command pending.
    virtual void reset() = 0;
    /// Advances by one step [s] under `gaz` (the kit plant also takes a shorter step).
    virtual void advance(double gaz, double h) = 0;
    virtual double height() const = 0;    ///< [m]
    virtual double climbRate() const = 0; ///< dh/dt [m/s]
    virtual std::unique_ptr<VerticalPlant> clone() const = 0;
};

class KitVerticalPlant : public VerticalPlant {
public:
    /// `step`: the fixed integration step [s] (> 0, checked by the emulator).
    explicit KitVerticalPlant(double step);

    void reset() override;
    /// A shorter step than the constructor's (the last one before a given time) uses the
    /// explicit midpoint rule, accurate enough for h < step.
    void advance(double gaz, double h) override;
    double height() const override { return m_c * m_x; }
    double climbRate() const override { return m_climbRate; }
    std::unique_ptr<VerticalPlant> clone() const override;

private:
    double m_step;
    Eigen::Matrix2d m_phi;   ///< e^{A step}
    Eigen::Vector2d m_gamma; ///< int_0^step e^{A s} ds B
    Eigen::Matrix2d m_a;
    Eigen::Vector2d m_b;
    Eigen::RowVector2d m_c;
    Eigen::Vector2d m_x = Eigen::Vector2d::Zero();
    double m_climbRate = 0.0;
};

class IdentifiedVerticalPlant : public VerticalPlant {
public:
    /// The plant's latency L less `ownLatency`, the emulator's own (its tick, its network) [s],
    /// on the grid of `step`. InputError when the emulator's own latency exceeds L by more than
    /// half a step (the model could not be flown as identified).
    IdentifiedVerticalPlant(const ident::IdentifiedPlant& plant, double step, double ownLatency);

    void reset() override;
    /// `h` must be the constructor's step (InputError otherwise).
    void advance(double gaz, double h) override;
    double height() const override { return m_drone.height(); }
    /// The mean climb rate over the last step [m/s].
    double climbRate() const override { return m_climbRate; }
    std::unique_ptr<VerticalPlant> clone() const override;

private:
    ident::IdentifiedDrone m_drone;
    double m_climbRate = 0.0;
};

/// The identified plant, or the kit's ssH when unset.
std::unique_ptr<VerticalPlant> makeVerticalPlant(const std::optional<ident::IdentifiedPlant>& plant,
                                                 double step, double ownLatency);

/// A VerticalPlant held by value: copies clone it (DroneEmulator is copied for snapshots).
class VerticalPlantHolder {
public:
    explicit VerticalPlantHolder(std::unique_ptr<VerticalPlant> plant) : m_plant(std::move(plant))
    {
    }
    VerticalPlantHolder(const VerticalPlantHolder& other) : m_plant(other.m_plant->clone()) {}
    VerticalPlantHolder& operator=(const VerticalPlantHolder& other)
    {
        if (this != &other)
            m_plant = other.m_plant->clone();
        return *this;
    }
    VerticalPlantHolder(VerticalPlantHolder&&) noexcept = default;
    VerticalPlantHolder& operator=(VerticalPlantHolder&&) noexcept = default;

    VerticalPlant* operator->() const { return m_plant.get(); }

private:
    std::unique_ptr<VerticalPlant> m_plant;
};

} // namespace ardrone::emulator
