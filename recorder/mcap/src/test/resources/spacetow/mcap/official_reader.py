"""Reads MCAP files with the official Python library (mcap 1.6.0), CRC validation on, and prints
what it found as one JSON document: header, schemas, channels, statistics, messages (indexed
reader, log-time order), messages (streamed reader, file order), attachments and metadata.

Usage: python3 official_reader.py FILE...
"""
import json
import sys
from importlib.metadata import version

from mcap.reader import SeekingReader
from mcap.records import Message
from mcap.stream_reader import StreamReader


def message_row(message):
    return [message.channel_id, message.sequence, message.log_time, message.publish_time, message.data.hex()]


def read(path):
    with open(path, "rb") as f:
        reader = SeekingReader(f, validate_crcs=True)
        header = reader.get_header()
        summary = reader.get_summary()
        indexed = [message_row(m) for _, _, m in reader.iter_messages(log_time_order=True)]
        attachments = [[a.name, a.media_type, a.log_time, a.create_time, a.data.hex()] for a in reader.iter_attachments()]
        metadata = [[m.name, dict(sorted(m.metadata.items()))] for m in reader.iter_metadata()]
    with open(path, "rb") as f:
        streamed = [message_row(r) for r in StreamReader(f, validate_crcs=True).records if isinstance(r, Message)]
    stats = summary.statistics
    return {
        "header": [header.profile, header.library],
        "schemas": [[s.id, s.name, s.encoding, s.data.hex()] for s in sorted(summary.schemas.values(), key=lambda s: s.id)],
        "channels": [[c.id, c.schema_id, c.topic, c.message_encoding, dict(sorted(c.metadata.items()))]
                     for c in sorted(summary.channels.values(), key=lambda c: c.id)],
        "statistics": None if stats is None else [stats.message_count, stats.channel_count, stats.chunk_count],
        "indexed_messages": indexed,
        "streamed_messages": streamed,
        "attachments": attachments,
        "metadata": metadata,
    }


if __name__ == "__main__":
    print(json.dumps({"mcap_version": version("mcap"), "files": {p: read(p) for p in sys.argv[1:]}}))
