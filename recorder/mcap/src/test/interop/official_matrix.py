"""The official Python MCAP writer's output matrix, for check-official-writer.sh.

usage: official_matrix.py write OUT_DIR                     writes every variant, prints their paths
       official_matrix.py check FILE CAT_JSONL [FILE CAT_JSONL...]
                                                           checks `spacetow mcap cat FILE --json` outputs

Variants: zstd, lz4 and no compression, each at chunk sizes 1 KiB, 64 KiB, 1 MiB and 8 MiB, plus
unchunked. The lz4 ones come as the writer makes them (lz4.frame defaults: linked 64 KiB blocks,
no checksums) and with independent blocks, block and content checksums, and 4 MiB blocks, by
calling lz4.frame with those settings in place of its defaults (the writer has no option for them).
About 10 MiB of messages on three channels: sizes from 1 byte to 40 KiB, the bytes drawn from a
seeded generator with repeats, so lz4 matches cross block boundaries and chunks fill to 8 MiB.
`check` compares every message (topic, sequence, log and publish time, data) in log-time order.
"""
import base64
import functools
import json
import os
import random
import sys
from importlib.metadata import version

import lz4.frame
import mcap.writer
from mcap.writer import CompressionType, Writer

SEED = 20261221
TOPICS = ["/a", "/b", "/c"]
TOTAL_BYTES = 10 << 20
CHUNK_SIZES = {"1k": 1 << 10, "64k": 64 << 10, "1m": 1 << 20, "8m": 8 << 20}
LZ4_FRAMES = {
    "lz4": {},
    "lz4-independent": dict(block_linked=False),
    "lz4-checksums": dict(block_checksum=True, content_checksum=True),
    "lz4-independent-checksums": dict(block_linked=False, block_checksum=True, content_checksum=True),
    "lz4-4mb-blocks": dict(block_size=lz4.frame.BLOCKSIZE_MAX4MB, content_checksum=True),
}
ORIGINAL_LZ4_COMPRESS = lz4.frame.compress


def messages():
    """(channel index, sequence, log_time, publish_time, data): the same list on every run."""
    rng = random.Random(SEED)
    pool = rng.randbytes(1 << 16)
    out = []
    total = 0
    sequence = 0
    while total < TOTAL_BYTES:
        size = rng.choice([1, 7, 100, 1000, 5000, 40000])
        parts = []
        while sum(len(p) for p in parts) < size:
            if rng.random() < 0.7:
                start = rng.randrange(len(pool) - 64)
                parts.append(pool[start:start + rng.randrange(4, 64)])
            else:
                parts.append(rng.randbytes(rng.randrange(1, 16)))
        data = b"".join(parts)[:size]
        time = 1_000_000_000 + sequence * 1_000_000
        out.append((sequence % 3, sequence, time, time - 7, data))
        total += size
        sequence += 1
    return out


def variants():
    for compression in ["zstd", "none"] + list(LZ4_FRAMES):
        for label, size in CHUNK_SIZES.items():
            yield compression + "-" + label, compression, dict(chunk_size=size)
    yield "unchunked", "none", dict(use_chunking=False)


def write(path, compression, options, listing):
    frame = LZ4_FRAMES.get(compression)
    lz4.frame.compress = functools.partial(ORIGINAL_LZ4_COMPRESS, **frame) if frame is not None else ORIGINAL_LZ4_COMPRESS
    kind = CompressionType.ZSTD if compression == "zstd" else CompressionType.NONE if compression == "none" \
        else CompressionType.LZ4
    with open(path, "wb") as f:
        writer = Writer(f, compression=kind, **options)
        writer.start(profile="", library="official-matrix")
        channels = [writer.register_channel(topic, "bytes", 0) for topic in TOPICS]
        for channel, sequence, log_time, publish_time, data in listing:
            writer.add_message(channels[channel], log_time, data, publish_time, sequence)
        writer.finish()
    lz4.frame.compress = ORIGINAL_LZ4_COMPRESS


def check(path, cat_path, expected):
    with open(cat_path) as f:
        lines = f.read().splitlines()
    if len(lines) != len(expected):
        fail("%s: %d messages read, %d written" % (path, len(lines), len(expected)))
    for i, (line, (channel, sequence, log_time, publish_time, data)) in enumerate(zip(lines, expected)):
        got = json.loads(line)
        want = {"topic": TOPICS[channel], "sequence": sequence, "log_time": str(log_time),
                "publish_time": str(publish_time), "data_base64": base64.b64encode(data).decode()}
        if got != want:
            fail("%s: message %d differs: read %s..., written %s..." % (path, i, str(got)[:200], str(want)[:200]))
    print("%s: %d messages identical" % (os.path.basename(path), len(lines)))


def fail(message):
    print("official_matrix: " + message, file=sys.stderr)
    sys.exit(1)


if __name__ == "__main__":
    if version("mcap") != "1.6.0":
        fail("needs mcap 1.6.0, found " + version("mcap"))
    if sys.argv[1] == "write":
        listing = messages()
        for name, compression, options in variants():
            path = os.path.join(sys.argv[2], name + ".mcap")
            write(path, compression, options, listing)
            print(path)
    elif sys.argv[1] == "check":
        listing = messages()
        for i in range(2, len(sys.argv), 2):
            check(sys.argv[i], sys.argv[i + 1], listing)
    else:
        fail("unknown command " + sys.argv[1])
