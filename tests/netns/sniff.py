"""Appends every frame seen on `lo` to a file until SIGTERM (a packet socket:
root only). Used by capture_secure_test.sh inside a namespace of its own."""
import signal
import socket
import sys

out = open(sys.argv[1], "wb")
sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.htons(0x0003))
sock.bind(("lo", 0))
sock.settimeout(0.2)
running = True


def stop(*_):
    global running
    running = False


signal.signal(signal.SIGTERM, stop)
out.flush()
while running:
    try:
        out.write(sock.recv(65535))
    except socket.timeout:
        pass
    out.flush()
