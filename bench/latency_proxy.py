#!/usr/bin/env python3
"""A TCP port in front of a PostgreSQL Unix socket that delays every message by
a fixed time each way: a network's round trip on one machine, for
sema-bench-server (docs/performance.md, Team server). Order is kept; bandwidth
is not limited.

    bench/latency_proxy.py --listen 127.0.0.1:6543 \\
        --socket /tmp/sema-pg-bench/.s.PGSQL.54329 --rtt-ms 1
    build/bench/sema-bench-server edits --at 'postgresql://sema@127.0.0.1:6543/sema?model=m' ...

Threads and time.sleep rather than asyncio: an event loop waits in whole
milliseconds (epoll), which would double a round trip of 1 ms.
"""
import argparse
import collections
import socket
import threading
import time


def pipe(source, target, delay):
    # Each chunk leaves `delay` after it arrived, not after the previous one
    # left, so the delay is latency and not a throughput limit.
    queue = collections.deque()
    ready = threading.Condition()

    def send():
        while True:
            with ready:
                while not queue:
                    ready.wait()
                due, data = queue.popleft()
            if data is None:
                break
            wait = due - time.monotonic()
            if wait > 0:
                time.sleep(wait)
            try:
                target.sendall(data)
            except OSError:
                break
        try:
            target.shutdown(socket.SHUT_WR)
        except OSError:
            pass

    sender = threading.Thread(target=send, daemon=True)
    sender.start()
    while True:
        try:
            data = source.recv(65536)
        except OSError:
            data = b""
        with ready:
            queue.append((time.monotonic() + delay, data or None))
            ready.notify()
        if not data:
            break
    sender.join()


def serve(client, unix_socket, delay):
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    server.connect(unix_socket)
    client.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    back = threading.Thread(target=pipe, args=(server, client, delay), daemon=True)
    back.start()
    pipe(client, server, delay)
    back.join()
    client.close()
    server.close()


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--listen", default="127.0.0.1:6543", help="HOST:PORT to accept on")
    p.add_argument("--socket", required=True, help="the server's Unix socket file")
    p.add_argument("--rtt-ms", type=float, default=1.0, help="round trip added (half each way)")
    a = p.parse_args()
    delay = a.rtt_ms / 2000.0
    host, port = a.listen.rsplit(":", 1)
    listener = socket.create_server((host, int(port)))
    while True:
        client, _ = listener.accept()
        threading.Thread(target=serve, args=(client, a.socket, delay), daemon=True).start()


if __name__ == "__main__":
    main()
