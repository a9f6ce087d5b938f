#include "app/report/report_evidence.h"

#include "core/io/csv_writer.h"

namespace ardrone::report {

std::string commandNumber(double value)
{
    return io::csvNumber(value);
}

Evidence::Evidence(std::string flightFolder, double customMass)
    : m_flightFolder(std::move(flightFolder)), m_customMass(customMass)
{
}

std::string Evidence::model(const std::string& arguments) const
{
    std::string command = "ardrone-lab model";
    if (customParameters())
        command += std::string(" --params ") + kParametersFileName;
    if (!arguments.empty())
        command += " " + arguments;
    return command + " --json";
}

std::string Evidence::loop(const std::string& command, const std::string& arguments) const
{
    std::string text = "ardrone-lab " + command + " " + arguments;
    if (customParameters())
        text += " --m " + commandNumber(m_customMass);
    return text + " --json";
}

std::string Evidence::plain(const std::string& command, const std::string& arguments) const
{
    return "ardrone-lab " + command + " " + arguments + " --json";
}

std::string Evidence::data(const std::string& file) const
{
    return "--data " + m_flightFolder + "/" + file;
}

std::string Evidence::identifyMass() const
{
    return customParameters() ? " --mass " + commandNumber(m_customMass) : std::string();
}

} // namespace ardrone::report
