#pragma once
/// \file The evidence under the report's tables: the `ardrone-lab` command lines that print
/// their numbers. They are meant to be run from the folder that holds the flights' folder (its
/// name only is printed, never a machine path), with the report's parameters.json beside it
/// when the report did not use the built-in parameters. Numbers are written as the shortest text
/// that reads back to the same double, so a command computes exactly what the report did.
#include <string>

namespace ardrone::report {

class Evidence {
public:
    /// `flightFolder`: the name of the flights' folder ("flight-data"); `customMass` > 0 when
    /// the report's parameters are not the built-in ones (their mass; the commands then read
    /// parameters.json, the schemes' commands take --m).
    Evidence(std::string flightFolder, double customMass);

    /// "ardrone-lab model [--params parameters.json] ARGUMENTS --json".
    std::string model(const std::string& arguments = {}) const;
    /// "ardrone-lab COMMAND ARGUMENTS [--m M] --json" for step and rlocus.
    std::string loop(const std::string& command, const std::string& arguments) const;
    /// "ardrone-lab COMMAND ARGUMENTS --json" for commands the parameters do not change.
    std::string plain(const std::string& command, const std::string& arguments) const;
    /// "--data flight-data/FILE".
    std::string data(const std::string& file) const;
    /// The mass option of `identify` when the parameters are not the built-in ones.
    std::string identifyMass() const;
    const std::string& flightFolder() const { return m_flightFolder; }
    bool customParameters() const { return m_customMass > 0.0; }

private:
    std::string m_flightFolder;
    double m_customMass;
};

/// `value` as a command-line number: the shortest text that reads back to it.
std::string commandNumber(double value);

/// The name of parameters.json in the report's folder.
constexpr const char* kParametersFileName = "parameters.json";

} // namespace ardrone::report
