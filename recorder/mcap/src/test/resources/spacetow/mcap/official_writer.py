"""Writes MCAP files with the official Python library (mcap 1.6.0) from a JSON description:
{"schemas": [[name, encoding, data_hex]], "channels": [[topic, encoding, schema_id, metadata]],
 "messages": [[channel_id, sequence, log_time, publish_time, data_hex]],
 "attachment": [log_time, create_time, name, media_type, data_hex], "metadata": [name, {k: v}]}
One file per variant: zstd, lz4 and uncompressed chunks, and unchunked.

Usage: python3 official_writer.py DESCRIPTION.json OUT_DIR
"""
import json
import os
import sys

from mcap.writer import CompressionType, Writer

VARIANTS = {
    "py-zstd": dict(compression=CompressionType.ZSTD, chunk_size=4096),
    "py-lz4": dict(compression=CompressionType.LZ4, chunk_size=4096),
    "py-none": dict(compression=CompressionType.NONE, chunk_size=4096),
    "py-unchunked": dict(use_chunking=False),
}


def write(description, path, options):
    with open(path, "wb") as f:
        writer = Writer(f, **options)
        writer.start(profile=description["header"][0], library=description["header"][1])
        for name, encoding, data in description["schemas"]:
            writer.register_schema(name, encoding, bytes.fromhex(data))
        for topic, encoding, schema_id, metadata in description["channels"]:
            writer.register_channel(topic, encoding, schema_id, metadata)
        messages = description["messages"]
        for i, (channel, sequence, log_time, publish_time, data) in enumerate(messages):
            writer.add_message(channel, log_time, bytes.fromhex(data), publish_time, sequence)
            if i == len(messages) // 2:
                log_time_a, create_time, name, media_type, data_a = description["attachment"]
                writer.add_attachment(create_time, log_time_a, name, media_type, bytes.fromhex(data_a))
        writer.add_metadata(*description["metadata"])
        writer.finish()


if __name__ == "__main__":
    with open(sys.argv[1]) as f:
        description = json.load(f)
    for name, options in VARIANTS.items():
        write(description, os.path.join(sys.argv[2], name + ".mcap"), options)
