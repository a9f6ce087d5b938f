#pragma once
// `ardrone-lab emulate` as a child process for the real-socket tests (another program holding
// ports, a deaf drone): free loopback ports picked by the test (bound to port 0 and read back,
// never 5554/5556), the child started on them, its output collected, and SIGTERM at the end.
#include <QElapsedTimer>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QUdpSocket>

#include <utility>

namespace testemulator {

/// Two distinct free UDP ports on 127.0.0.1 (bound at once, read back, released).
inline std::pair<quint16, quint16> freeUdpPorts()
{
    QUdpSocket first, second;
    if (!first.bind(QHostAddress::LocalHost, 0) || !second.bind(QHostAddress::LocalHost, 0))
        qFatal("no free UDP port on 127.0.0.1");
    return {first.localPort(), second.localPort()};
}

/// The program under test (set by CMake).
inline QString program()
{
    return QStringLiteral(ARDRONE_CLI_EXECUTABLE);
}

/// Longest wait for a child to start or to end [ms].
constexpr int kChildTimeoutMs = 15000;

class EmulatorProcess {
public:
    EmulatorProcess() = default;
    EmulatorProcess(const EmulatorProcess&) = delete;
    EmulatorProcess& operator=(const EmulatorProcess&) = delete;
    ~EmulatorProcess() { stop(); }

    /// start() on two free ports the test picks (navdataPort(), atPort()).
    bool startOnFreePorts(const QStringList& arguments = {})
    {
        const auto [navdata, at] = freeUdpPorts();
        return start(navdata, at, arguments);
    }

    /// Starts `ardrone-lab emulate --navdata-port N --at-port A ARGS` and waits until it says it
    /// listens; false (with output() and errors() telling why) when it does not.
    bool start(quint16 navdataPort, quint16 atPort, const QStringList& arguments = {})
    {
        m_navdataPort = navdataPort;
        m_atPort = atPort;
        m_process.setProgram(program());
        m_process.setArguments(QStringList{QStringLiteral("emulate"),
                                           QStringLiteral("--navdata-port"),
                                           QString::number(navdataPort),
                                           QStringLiteral("--at-port"), QString::number(atPort)} +
                               arguments);
        m_process.start();
        if (!m_process.waitForStarted(kChildTimeoutMs))
            return false;
        return waitForOutput(QStringLiteral("emulated AR.Drone on"));
    }

    /// Reads the child's stdout until it holds `text` (true), the child ends or kChildTimeoutMs
    /// pass (a bound for a hung child, not a timing under test).
    bool waitForOutput(const QString& text)
    {
        QElapsedTimer waited;
        waited.start();
        while (!output().contains(text) && waited.elapsed() < kChildTimeoutMs &&
               m_process.state() == QProcess::Running)
            m_process.waitForReadyRead(200);
        return output().contains(text);
    }

    /// Everything it wrote to stdout so far.
    QString output()
    {
        m_out += QString::fromUtf8(m_process.readAllStandardOutput());
        return m_out;
    }
    QString errors()
    {
        m_err += QString::fromUtf8(m_process.readAllStandardError());
        return m_err;
    }

    /// SIGTERM (the emulator quits on it) and the end of the child.
    void stop()
    {
        if (m_process.state() == QProcess::NotRunning)
            return;
        m_process.terminate();
        if (!m_process.waitForFinished(kChildTimeoutMs))
            m_process.kill();
        m_process.waitForFinished(kChildTimeoutMs);
        output();
        errors();
    }

    QProcess& process() { return m_process; }
    quint16 navdataPort() const { return m_navdataPort; }
    quint16 atPort() const { return m_atPort; }
    /// "why it did not start", for a failed start().
    QString failure() { return output() + errors(); }

private:
    QProcess m_process;
    quint16 m_navdataPort = 0;
    quint16 m_atPort = 0;
    QString m_out;
    QString m_err;
};

} // namespace testemulator
