#include "app/link/udp_ports.h"

#include <QCoreApplication>
#include <QUdpSocket>

namespace ardrone::link {

namespace {
QString hostText(const QHostAddress& address)
{
    bool isV4 = false;
    const quint32 v4 = address.toIPv4Address(&isV4);
    return isV4 ? QHostAddress(v4).toString() : address.toString();
}
} // namespace

QString bindExclusively(QUdpSocket& socket, const QHostAddress& address, quint16 port,
                        const QString& what)
{
    if (socket.bind(address, port, QAbstractSocket::DontShareAddress))
        return {};
    const QString where = QStringLiteral("%1:%2").arg(hostText(address)).arg(port);
    if (socket.error() == QAbstractSocket::AddressInUseError)
        return QCoreApplication::translate("ardrone::link",
                                           "cannot use %1 port %2: it is in use by another program")
            .arg(what, where);
    return QCoreApplication::translate("ardrone::link", "cannot use %1 port %2: %3")
        .arg(what, where, socket.errorString());
}

int readDatagrams(QUdpSocket& socket, const std::function<void(const QNetworkDatagram&)>& take)
{
    int taken = 0;
    while (taken < kMaxDatagramsPerRead && socket.hasPendingDatagrams()) {
        const QNetworkDatagram datagram = socket.receiveDatagram();
        ++taken;
        if (datagram.isValid())
            take(datagram);
    }
    return taken;
}

QString senderText(const QNetworkDatagram& datagram)
{
    return QStringLiteral("%1:%2")
        .arg(hostText(datagram.senderAddress()))
        .arg(datagram.senderPort());
}

bool sameEndpoint(const QHostAddress& a, quint16 aPort, const QHostAddress& b, quint16 bPort)
{
    return aPort == bPort && a.isEqual(b, QHostAddress::ConvertV4MappedToIPv4);
}

} // namespace ardrone::link
