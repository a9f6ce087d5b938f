#pragma once
/// \file The workbench's UDP sockets (the link's and the emulator's): bound exclusively, never
/// sharing an address:port with another program, and read in bounded batches whatever arrives.
#include <QHostAddress>
#include <QNetworkDatagram>
#include <QString>

#include <functional>

class QUdpSocket;

namespace ardrone::link {

/// Datagrams taken from a socket in one go: a flood never holds a thread in its read loop past
/// a deadline; the rest is read at the next call.
constexpr int kMaxDatagramsPerRead = 64;

/// Binds `socket` to `address`:`port` (0: a free port of the system's choosing) with no address
/// sharing. "" on success; else one sentence naming the port: "cannot use navdata port
/// 127.0.0.1:5554: it is in use by another program".
QString bindExclusively(QUdpSocket& socket, const QHostAddress& address, quint16 port,
                        const QString& what);

/// Reads at most kMaxDatagramsPerRead pending datagrams, each passed to `take`; returns how
/// many were read. Called from the socket's readyRead and from the owner's periodic timer,
/// so the socket is drained even when its read notification stalls under a flood.
int readDatagrams(QUdpSocket& socket, const std::function<void(const QNetworkDatagram&)>& take);

/// "address:port" of a datagram's sender (IPv4-mapped IPv6 shown as IPv4).
QString senderText(const QNetworkDatagram& datagram);

/// The same host (IPv4-mapped IPv6 equal to IPv4) and port.
bool sameEndpoint(const QHostAddress& a, quint16 aPort, const QHostAddress& b, quint16 bPort);

} // namespace ardrone::link
