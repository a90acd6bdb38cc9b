"""Format-2 traces (docs/trace-format.md) through the official Python MCAP reader (mcap 1.6.0, CRCs
on) and its Protobuf decoder (mcap-protobuf-support 0.6.0), run by TraceProtobufInteropTest.

usage: check_v2_python.py TRACE EXPECTED.json [TRACE EXPECTED.json]...

Every message of every channel is decoded with the schema embedded in the trace. The /input,
/state, /events and /contacts values are compared with EXPECTED (written by the Java reader): integers
exactly, doubles by their IEEE 754 bits. Prints one line per trace; exits non-zero on the first
difference.
"""
import json
import struct
import sys
from importlib.metadata import version

from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory


def fail(message):
    print("check_v2_python: " + message, file=sys.stderr)
    sys.exit(1)


def bits(value):
    return "%016x" % struct.unpack("<Q", struct.pack("<d", value))[0]


TYPES = {0: "static", 1: "dynamic", 2: "kinematic"}


def check_state(path, message, expected):
    where = "%s: /state of update %d" % (path, message.update)
    if expected is None:
        fail(where + ": not in the expected states")
    if "%016x" % message.hash != expected["hash"]:
        fail("%s: hash %016x, expected %s" % (where, message.hash, expected["hash"]))
    if len(message.bodies) != len(expected["bodies"]):
        fail("%s: %d bodies, expected %d" % (where, len(message.bodies), len(expected["bodies"])))
    for body, want in zip(message.bodies, expected["bodies"]):
        got = [bits(body.x), bits(body.y), bits(body.angle), bits(body.vx), bits(body.vy), bits(body.angular_velocity)]
        if body.id != want["id"] or body.role != want["role"] or TYPES[body.type] != want["type"] or got != want["bits"]:
            fail("%s: body %d (%s) is %s, expected %s" % (where, body.id, body.role, got, want))


def check_event(path, message, expected):
    where = "%s: /events message of update %d (%s)" % (path, message.update, message.kind)
    want = json.loads(expected)
    if want["update"] != message.update or want["kind"] != message.kind:
        fail("%s: expected %s" % (where, expected))
    names = [k for k in want if k not in ("update", "kind") and not (k.endswith("Bits") and k[:-4] in want)]
    if names != [f.name for f in message.fields]:
        fail("%s: fields %s, expected %s" % (where, [f.name for f in message.fields], names))
    for field in message.fields:
        value = getattr(field, field.WhichOneof("value"))
        kind = field.WhichOneof("value")
        if kind == "number":
            ok = bits(value) == want[field.name + "Bits"]
        elif kind == "point":
            ok = [bits(value.x), bits(value.y)] == [want[field.name]["xBits"], want[field.name]["yBits"]]
        else:
            ok = value == want[field.name]
        if not ok:
            fail("%s: field %s is %r, expected %r" % (where, field.name, value, want[field.name]))


def check_contacts(path, message, expected):
    where = "%s: /contacts of update %d" % (path, message.update)
    if expected is None:
        fail(where + ": not in the expected contacts")
    if len(message.points) != len(expected["points"]):
        fail("%s: %d points, expected %d" % (where, len(message.points), len(expected["points"])))
    for point, want in zip(message.points, expected["points"]):
        got = [bits(point.x), bits(point.y), bits(point.normal_x), bits(point.normal_y), bits(point.separation),
               bits(point.normal_impulse), bits(point.tangent_impulse)]
        names = [point.body_a, point.role_a, point.body_b, point.role_b]
        if names != [want["bodyA"], want["roleA"], want["bodyB"], want["roleB"]] or got != want["bits"]:
            fail("%s: point %s %s, expected %s" % (where, names, got, want))


def check(path, expected_path):
    with open(expected_path) as f:
        expected = json.load(f)
    states = {s["update"]: s for s in expected["states"]}
    events = list(expected["events"])
    contacts = {c["update"]: c for c in expected["contacts"]}
    counts = {}
    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True, decoder_factories=[DecoderFactory()])
        total = reader.get_summary().statistics.message_count
        for schema, channel, message, decoded in reader.iter_decoded_messages(log_time_order=False):
            if channel.message_encoding != "protobuf" or schema.encoding != "protobuf":
                fail("%s: channel %s is not protobuf" % (path, channel.topic))
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic == "/state":
                check_state(path, decoded, states.pop(decoded.update, None))
            elif channel.topic == "/input":
                want = expected["inputs"][decoded.update - 1]
                if decoded.bits != want:
                    fail("%s: /input of update %d has bits %d, expected %d" % (path, decoded.update, decoded.bits, want))
            elif channel.topic == "/contacts":
                check_contacts(path, decoded, contacts.pop(decoded.update, None))
            elif channel.topic == "/events":
                if not events:
                    fail(path + ": more /events messages than expected")
                check_event(path, decoded, events.pop(0))
    if states or events or contacts:
        fail("%s: %d states, %d events and %d contact messages expected but not found"
             % (path, len(states), len(events), len(contacts)))
    if sum(counts.values()) != total:
        fail("%s: decoded %d messages of %d" % (path, sum(counts.values()), total))
    print("%s: ok, every message decoded: %s" % (path, ", ".join("%s %d" % (t, counts[t]) for t in sorted(counts))))


def main(argv):
    if version("mcap") != "1.6.0" or version("mcap-protobuf-support") != "0.6.0":
        fail("mcap 1.6.0 and mcap-protobuf-support 0.6.0 are required")
    pairs = argv[1:]
    for i in range(0, len(pairs), 2):
        check(pairs[i], pairs[i + 1])
    print("%d traces checked with the official Python reader and Protobuf decoder" % (len(pairs) // 2))


if __name__ == "__main__":
    main(sys.argv)
