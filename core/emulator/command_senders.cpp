#include "core/emulator/command_senders.h"

#include <algorithm>

namespace ardrone::emulator {

namespace {
/// Senders named in a report or the navdata option (the most recent ones).
constexpr std::size_t kNamedSenders = 3;
} // namespace

std::string sendersListText(const std::vector<SenderRecord>& commanding)
{
    if (commanding.size() < 2)
        return {};
    const std::size_t named = std::min(commanding.size(), kNamedSenders);
    std::string text;
    for (std::size_t i = 0; i < named; ++i) {
        if (i > 0)
            text += i + 1 == named && named == commanding.size() ? " and " : ", ";
        text += commanding[i].sender;
    }
    if (named < commanding.size())
        text += " and " + std::to_string(commanding.size() - named) + " more";
    return text;
}

void CommandSenders::note(const std::string& sender, std::size_t commands, double now)
{
    if (commands == 0)
        return;
    auto found = std::find_if(m_senders.begin(), m_senders.end(),
                              [&](const SenderRecord& record) { return record.sender == sender; });
    SenderRecord record;
    if (found != m_senders.end()) {
        record = *found;
        m_senders.erase(found);
    } else {
        record.sender = sender;
        if (m_senders.size() >= kMaxTrackedSenders)
            m_senders.erase(m_senders.begin()); // forget the least recent
    }
    record.commands += commands;
    record.lastCommand = now;
    m_senders.push_back(record);
    const std::vector<SenderRecord> active = commanding(now);
    if (active.size() < 2) {
        m_conflict = false;
    } else if (!m_conflict) {
        m_conflict = true;
        m_report = protocol::commandSendersText(navdataOption(now));
    }
}

std::vector<SenderRecord> CommandSenders::commanding(double now) const
{
    std::vector<SenderRecord> active;
    for (auto it = m_senders.rbegin(); it != m_senders.rend(); ++it)
        if (now - it->lastCommand <= kSendersWindow)
            active.push_back(*it);
    return active;
}

std::vector<SenderRecord> CommandSenders::all() const
{
    return std::vector<SenderRecord>(m_senders.rbegin(), m_senders.rend());
}

std::string CommandSenders::takeConflictReport()
{
    std::string report;
    report.swap(m_report);
    return report;
}

protocol::NavdataSenders CommandSenders::navdataOption(double now) const
{
    const std::vector<SenderRecord> active = commanding(now);
    protocol::NavdataSenders option;
    option.commanding = std::uint16_t(std::min<std::size_t>(active.size(), 0xFFFF));
    option.setText(sendersListText(active));
    return option;
}

void CommandSenders::clear()
{
    m_senders.clear();
    m_conflict = false;
    m_report.clear();
}

} // namespace ardrone::emulator
