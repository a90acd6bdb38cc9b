"""Interop check of SpaceTow traces (docs/trace-format.md), run by check-traces.sh.

usage: check_traces.py PACKAGE_SCHEMAS_DIR SHIPPED_FOXGLOVE_DIR TRACE...

1. The Foxglove schemas shipped as resources equal the published ones (PACKAGE_SCHEMAS_DIR holds
   SceneUpdate.json and Log.json taken out of the @foxglove/schemas npm package).
2. Every trace opens in the official Python MCAP reader (mcap 1.6.0) with CRC validation on, both
   streamed and through the summary, and the two agree.
3. Every /foxglove/scene and /foxglove/log message validates against the published schema, and
   every other message against the JSON Schema embedded in the trace for its channel; the
   embedded Foxglove schemas equal the published ones.
Prints one line per trace and exits non-zero on the first problem.
"""
import io
import json
import os
import sys
from importlib.metadata import version

import jsonschema
from mcap.reader import make_reader
from mcap.stream_reader import StreamReader

FOXGLOVE = {"/foxglove/scene": "SceneUpdate", "/foxglove/log": "Log"}


def fail(message):
    print("check_traces: " + message, file=sys.stderr)
    sys.exit(1)


def load(path):
    with open(path, "rb") as f:
        return json.load(f)


def validator(schema):
    cls = jsonschema.validators.validator_for(schema, default=jsonschema.Draft202012Validator)
    cls.check_schema(schema)
    return cls(schema)


def check_shipped(package_dir, shipped_dir):
    published = {}
    for name in FOXGLOVE.values():
        published[name] = load(os.path.join(package_dir, name + ".json"))
        shipped = load(os.path.join(shipped_dir, name + ".json"))
        if shipped != published[name]:
            fail("shipped foxglove schema %s.json differs from @foxglove/schemas 2.1.0" % name)
    return published


def check_trace(path, published):
    with open(path, "rb") as f:
        data = f.read()
    reader = make_reader(io.BytesIO(data), validate_crcs=True)
    summary = reader.get_summary()
    if summary is None:
        fail(path + ": no summary section")
    indexed = [(c.topic, m.sequence, m.log_time, m.data) for _, c, m in reader.iter_messages(log_time_order=False)]
    streamed = []
    channels = {}
    for record in StreamReader(io.BytesIO(data), validate_crcs=True).records:
        kind = type(record).__name__
        if kind == "Channel":
            channels[record.id] = record.topic
        elif kind == "Message":
            streamed.append((channels[record.channel_id], record.sequence, record.log_time, record.data))
    if sorted(indexed) != sorted(streamed):
        fail("%s: the indexed and streamed readers disagree (%d vs %d messages)" % (path, len(indexed), len(streamed)))
    if summary.statistics.message_count != len(indexed):
        fail("%s: statistics say %d messages, the reader found %d" % (path, summary.statistics.message_count, len(indexed)))
    metadata = {m.name: m.metadata for m in reader.iter_metadata()}
    if metadata.get("spacetow.run", {}).get("format_version") != "1":
        fail(path + ": no spacetow.run metadata with format_version 1")
    validators = {}
    for channel in summary.channels.values():
        schema = summary.schemas[channel.schema_id]
        if channel.message_encoding != "json" or schema.encoding != "jsonschema":
            fail("%s: channel %s must be json with a jsonschema schema" % (path, channel.topic))
        embedded = json.loads(schema.data)
        if channel.topic in FOXGLOVE:
            name = FOXGLOVE[channel.topic]
            if embedded != published[name] or schema.name != "foxglove." + name:
                fail("%s: channel %s does not carry the published foxglove.%s schema" % (path, channel.topic, name))
            validators[channel.topic] = validator(published[name])
        else:
            validators[channel.topic] = validator(embedded)
    counts = {}
    for topic, sequence, _, payload in indexed:
        errors = sorted(validators[topic].iter_errors(json.loads(payload)), key=lambda e: list(e.path))
        if errors:
            fail("%s: %s message %d does not validate: %s at %s" % (path, topic, sequence, errors[0].message,
                                                                  "/".join(map(str, errors[0].path))))
        counts[topic] = counts.get(topic, 0) + 1
    if not any(topic in FOXGLOVE for topic in counts):
        fail(path + ": no /foxglove/* messages (record with --foxglove)")
    print("%s: ok, %s" % (path, ", ".join("%s %d" % (t, counts[t]) for t in sorted(counts))))


def main(argv):
    if len(argv) < 4:
        fail("usage: check_traces.py PACKAGE_SCHEMAS_DIR SHIPPED_FOXGLOVE_DIR TRACE...")
    if version("mcap") != "1.6.0":
        fail("mcap 1.6.0 is required, found " + version("mcap"))
    published = check_shipped(argv[1], argv[2])
    for path in argv[3:]:
        check_trace(path, published)
    print("%d traces checked: official reader with CRCs, schemas and Foxglove messages all valid" % (len(argv) - 3))


if __name__ == "__main__":
    main(sys.argv)
