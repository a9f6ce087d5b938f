#!/usr/bin/env python3
"""A third-party AR.Drone 2.0 client written only from the protocol notes
(shared/reference/ardrone-protocol.md), Python 3 standard library only. It starts
`ardrone-lab emulate` on free loopback ports and flies it: navdata ping, navdata_demo by
AT*CONFIG, ACK clear, take-off, hold, climb, 3 s without commands (com watchdog: bit 30 set,
the drone hovers and still flies), resume, land.

usage: protocol_client.py PATH/TO/ardrone-lab
Exit code 0 when every check passes, 1 otherwise (the failed check is printed).
"""
import select
import socket
import struct
import subprocess
import sys
import time

HOST = "127.0.0.1"
NAVDATA_HEADER = 0x55667788
REF_BASE = (1 << 18) | (1 << 20) | (1 << 22) | (1 << 24) | (1 << 28)  # 0x11540000: land
REF_TAKEOFF = REF_BASE | (1 << 9)
BIT_FLYING, BIT_ACK, BIT_DEMO, BIT_BOOTSTRAP, BIT_COM_WATCHDOG = 0, 6, 10, 11, 30
TAG_DEMO, TAG_CHECKSUM = 0, 0xFFFF
COMMAND_PERIOD = 0.03  # [s]


class CheckFailed(Exception):
    pass


def check(condition, message):
    if not condition:
        raise CheckFailed(message)
    print("ok:", message)


def free_udp_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        probe.bind((HOST, 0))
        return probe.getsockname()[1]


def float_bits(value):
    """A float argument: the int32 with the bits of the IEEE-754 float32."""
    return struct.unpack("<i", struct.pack("<f", value))[0]


class Navdata:
    """One decoded packet: state, sequence, and the demo option's altitude [m] if present."""

    def __init__(self, state, sequence, altitude, battery, ctrl_state):
        self.state = state
        self.sequence = sequence
        self.altitude = altitude
        self.battery = battery
        self.ctrl_state = ctrl_state

    def bit(self, number):
        return (self.state >> number) & 1 == 1


def parse_navdata(data):
    """None for a packet the notes say to drop (bad header, truncated, wrong checksum)."""
    if len(data) < 16:
        return None
    header, state, sequence, _vision = struct.unpack_from("<IIII", data, 0)
    if header != NAVDATA_HEADER:
        return None
    offset, altitude, battery, ctrl_state = 16, None, None, None
    while offset + 4 <= len(data):
        tag, size = struct.unpack_from("<HH", data, offset)
        if size < 4 or offset + size > len(data):
            return None
        if tag == TAG_DEMO:
            ctrl_state, battery = struct.unpack_from("<II", data, offset + 4)
            (altitude_mm,) = struct.unpack_from("<i", data, offset + 4 + 20)
            altitude = altitude_mm / 1000.0
        elif tag == TAG_CHECKSUM:
            (expected,) = struct.unpack_from("<I", data, offset + 4)
            if sum(data[:offset]) & 0xFFFFFFFF != expected:
                return None
        offset += size
    return Navdata(state, sequence, altitude, battery, ctrl_state)


class Client:
    def __init__(self, navdata_port, at_port):
        self.navdata_address = (HOST, navdata_port)
        self.at_address = (HOST, at_port)
        self.navdata = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.navdata.bind((HOST, 0))
        self.at = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sequence = 0
        self.last = None  # the newest Navdata
        self.history = []  # (receive time, Navdata)
        self.last_ping = 0.0

    def ping(self):
        self.navdata.sendto(b"\x01\x00\x00\x00", self.navdata_address)
        self.last_ping = time.monotonic()

    def command(self, name, *arguments):
        self.sequence += 1
        text = "AT*%s=%d" % (name, self.sequence)
        for argument in arguments:
            text += "," + (('"%s"' % argument) if isinstance(argument, str) else str(argument))
        return text + "\r"

    def send(self, *commands):
        datagram = "".join(commands).encode("ascii")
        assert len(datagram) <= 1024
        self.at.sendto(datagram, self.at_address)

    def receive(self, timeout):
        ready, _, _ = select.select([self.navdata], [], [], max(0.0, timeout))
        while ready:
            data = self.navdata.recv(4096)
            packet = parse_navdata(data)
            newer = packet is not None and (self.last is None or
                                            packet.sequence > self.last.sequence)
            if newer:
                self.last = packet
                self.history.append((time.monotonic(), packet))
            ready, _, _ = select.select([self.navdata], [], [], 0.0)

    def run(self, duration, commands=None, until=None):
        """Sends commands() every 30 ms (None: stays silent) and reads navdata for `duration`
        seconds or until `until(last)` holds; re-pings when the stream stops. True if until held."""
        end = time.monotonic() + duration
        next_command = time.monotonic()
        while time.monotonic() < end:
            now = time.monotonic()
            if commands is not None and now >= next_command:
                self.send(*commands())
                next_command += COMMAND_PERIOD
            newest = self.history[-1][0] if self.history else 0.0
            if now - max(newest, self.last_ping) > 0.5:
                self.ping()
            wake = min(end, now + 0.1, next_command if commands else end)
            self.receive(wake - time.monotonic())
            if until is not None and self.last is not None and until(self.last):
                return True
        return False

    def hover(self, ref=REF_TAKEOFF):
        return [self.command("REF", ref), self.command("PCMD", 0, 0, 0, 0, 0)]

    def gaz(self, value):
        return [self.command("REF", REF_TAKEOFF),
                self.command("PCMD", 1, 0, 0, float_bits(value), 0)]


def fly(client):
    client.ping()
    check(client.run(2.0, until=lambda p: p.bit(BIT_BOOTSTRAP)), "bootstrap navdata after a ping")
    check(client.last.altitude is None, "bootstrap packets carry no demo option")

    client.send(client.command("CONFIG", "general:navdata_demo", "TRUE"))
    check(client.run(1.0, until=lambda p: p.bit(BIT_ACK) and p.bit(BIT_DEMO)),
          "AT*CONFIG navdata_demo acknowledged (bits 6 and 10)")
    check(client.last.altitude is not None and not client.last.bit(BIT_BOOTSTRAP),
          "demo option (tag 0) present, bootstrap bit clear")
    client.send(client.command("CTRL", 5, 0))
    check(client.run(1.0, until=lambda p: not p.bit(BIT_ACK)), "ACK cleared by AT*CTRL=5,0")

    check(client.run(6.0, client.hover,
                     until=lambda p: p.bit(BIT_FLYING) and abs(p.altitude - 0.3) < 0.03),
          "take-off by AT*REF reaches about 0.3 m")
    # The identified drone (the default) settles its take-off climb in about 2 s (zeta wn = 1.8/s).
    client.run(2.5, client.hover)
    start = client.last.altitude
    client.run(1.0, client.hover)
    check(abs(client.last.altitude - start) < 0.02, "hover PCMD holds the height (%.3f m -> %.3f m)"
          % (start, client.last.altitude))

    client.run(1.0, lambda: client.gaz(0.3))
    # A third of 0.3 x 0.7 m/s (the vertical-speed limit) for 1 s, far above the altimeter's few
    # millimetres of noise (the identified drone climbed 0.111 m here).
    check(client.last.altitude > start + 0.07, "gaz 0.3 for 1 s climbs (%.3f m)" % client.last.altitude)

    silence_start = time.monotonic()
    client.run(3.0)  # no commands at all
    during = [(t - silence_start, p) for t, p in client.history if t >= silence_start]
    fired = [t for t, p in during if p.bit(BIT_COM_WATCHDOG)]
    check(fired and 1.5 <= fired[0] <= 2.6, "com watchdog bit 30 set after about 2 s of silence "
          "(%s s)" % ("%.2f" % fired[0] if fired else "never"))
    hovering = [p.altitude for t, p in during if t >= fired[0] + 0.5]
    check(len(hovering) >= 4 and max(hovering) - min(hovering) < 0.015,
          "the drone hovers where it is (%d packets within %.1f mm)"
          % (len(hovering), 1000.0 * (max(hovering) - min(hovering)) if hovering else 0.0))
    check(client.last.bit(BIT_FLYING) and client.last.altitude > start,
          "still flying after 3 s of silence (%.3f m): it did not land by itself"
          % client.last.altitude)

    client.send(client.command("COMWDG"))
    check(client.run(1.0, client.hover, until=lambda p: not p.bit(BIT_COM_WATCHDOG)),
          "commands again clear bit 30")
    check(client.last.bit(BIT_FLYING), "still flying after the resume")

    check(client.run(8.0, lambda: client.hover(REF_BASE),
                     until=lambda p: not p.bit(BIT_FLYING) and p.altitude == 0.0),
          "AT*REF land: landed, altitude 0")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    started = time.monotonic()
    navdata_port, at_port = free_udp_port(), free_udp_port()
    while at_port == navdata_port:
        at_port = free_udp_port()
    emulator = subprocess.Popen(
        [sys.argv[1], "emulate", "--navdata-port", str(navdata_port), "--at-port", str(at_port),
         "--duration", "40"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    status = 0
    try:
        fly(Client(navdata_port, at_port))
    except CheckFailed as failure:
        print("FAILED:", failure)
        status = 1
    finally:
        emulator.terminate()
        output, _ = emulator.communicate(timeout=10)
        print("--- emulator output ---\n" + output.strip())
    print("wall time %.1f s" % (time.monotonic() - started))
    return status


if __name__ == "__main__":
    sys.exit(main())
