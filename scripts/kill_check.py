#!/usr/bin/env python3
"""Checks one killed recording against its recovery, for scripts/kill-test.sh.

Usage: kill_check.py PARTIAL RECOVERED

Walks PARTIAL's record framing itself (independently of the Java library): every Chunk record
that lies wholly inside the file is a completed chunk, and its messages (decompressed here) must
all be in RECOVERED. RECOVERED is read with the official MCAP reader, CRC validation on.
Prints "<completed chunks> <messages in them> <recovered messages> <recovered /state messages>".
"""
import struct
import sys

import lz4.frame
import zstandard
from mcap.reader import make_reader

MAGIC = b"\x89MCAP0\r\n"
CHUNK, MESSAGE = 0x06, 0x05


def records(data, start):
    """(opcode, body) of each record wholly inside data, from start, in order."""
    pos = start
    while pos + 9 <= len(data):
        opcode = data[pos]
        (length,) = struct.unpack_from("<Q", data, pos + 1)
        if pos + 9 + length > len(data):
            return
        yield opcode, data[pos + 9:pos + 9 + length]
        pos += 9 + length


def chunk_records(body):
    """The uncompressed records of a Chunk record body."""
    pos = 8 + 8 + 8 + 4  # start time, end time, uncompressed size, uncompressed CRC
    (n,) = struct.unpack_from("<I", body, pos)
    compression = body[pos + 4:pos + 4 + n].decode()
    pos += 4 + n
    (size,) = struct.unpack_from("<Q", body, pos)
    payload = body[pos + 8:pos + 8 + size]
    if compression == "zstd":
        payload = zstandard.ZstdDecompressor().decompressobj().decompress(payload)
    elif compression == "lz4":
        payload = lz4.frame.decompress(payload)
    elif compression:
        raise SystemExit("unknown chunk compression " + compression)
    return records(payload, 0)


def message_key(body):
    channel, sequence = struct.unpack_from("<HI", body, 0)
    return channel, sequence


def completed(path):
    data = open(path, "rb").read()
    if not data.startswith(MAGIC):
        return 0, set()
    chunks, keys = 0, set()
    for opcode, body in records(data, len(MAGIC)):
        if opcode == CHUNK:
            chunks += 1
            keys.update(message_key(b) for op, b in chunk_records(body) if op == MESSAGE)
        elif opcode == MESSAGE:
            keys.add(message_key(body))
    return chunks, keys


def recovered(path):
    keys, states = set(), 0
    with open(path, "rb") as f:
        for schema, channel, message in make_reader(f, validate_crcs=True).iter_messages():
            keys.add((channel.id, message.sequence))
            states += channel.topic == "/state"
    return keys, states


def main():
    partial, recovered_file = sys.argv[1], sys.argv[2]
    chunks, expected = completed(partial)
    got, states = recovered(recovered_file)
    missing = expected - got
    if missing:
        raise SystemExit("%d messages of completed chunks are not in %s, e.g. %s"
                         % (len(missing), recovered_file, sorted(missing)[:3]))
    print(chunks, len(expected), len(got), states)


if __name__ == "__main__":
    main()
