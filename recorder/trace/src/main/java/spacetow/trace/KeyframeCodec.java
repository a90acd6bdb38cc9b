package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.Body;
import crappy.dynamics.BodyState;
import crappy.dynamics.Connector;
import crappy.dynamics.ConnectorState;
import crappy.dynamics.DynamicsState;
import crappy.dynamics.Joint;
import crappy.dynamics.JointState;
import crappy.dynamics.JointsState;
import crappy.dynamics.WarmStartState;
import crappy.world.WorldState;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.function.IntFunction;

/**
 * A full engine state ({@link WorldState}) as the {@code world} object of a {@code /keyframes}
 * message, and back. Every double is written as raw bits only ({@code ...Bits} fields), since a
 * keyframe is for machines. Format 2 stores the same state as typed fields
 * ({@link KeyframeWorldProto}), which is also what this object is written from. What cannot be
 * written (user data, callbacks, shapes, connector definitions) is taken from the objects of the world being restored, which the simulation
 * rebuilt from the same level.
 */
final class KeyframeCodec {
    private KeyframeCodec() {
    }

    /** Writes {@code state} as one JSON object, through its typed message ({@link KeyframeWorldProto}). */
    static void write(JsonGenerator g, WorldState state) throws IOException {
        KeyframeWorldProto.writeJson(g, KeyframeWorldProto.of(state), "keyframe.world");
    }

    /**
     * The {@link WorldState} a {@code world} object describes, built on the restoring world's own
     * objects: {@code bodies} and {@code connectors} give the object for an id (or null when the
     * restoring simulation has none, which is a format error).
     */
    static WorldState read(JsonNode world, IntFunction<Body> bodies, IntFunction<Connector> connectors, String where) {
        return read(world, bodies, connectors, id -> null, where);
    }

    /** As {@link #read(JsonNode, IntFunction, IntFunction, String)}, for a world with joints, which {@code joints} gives by id. */
    static WorldState read(JsonNode world, IntFunction<Body> bodies, IntFunction<Connector> connectors,
            IntFunction<Joint> joints, String where) {
        List<BodyState> bodyStates = new ArrayList<>();
        for (JsonNode b : array(world, "bodies", where)) {
            bodyStates.add(readBody(b, bodies, where + ".bodies[" + bodyStates.size() + "]"));
        }
        List<ConnectorState> connectorStates = new ArrayList<>();
        for (JsonNode c : array(world, "connectors", where)) {
            String at = where + ".connectors[" + connectorStates.size() + "]";
            int id = (int) TraceJson.integer(c, "id", at);
            Connector connector = connectors.apply(id);
            if (connector == null) {
                throw new TraceFormatException(at + ".id " + id + " names no connector of the rebuilt simulation");
            }
            connectorStates.add(new ConnectorState(connector, TraceJson.exact(c, "length", at),
                    TraceJson.exact(c, "tension", at)));
        }
        List<WarmStartState.Point> points = new ArrayList<>();
        for (JsonNode p : array(world, "contacts", where)) {
            String at = where + ".contacts[" + points.size() + "]";
            points.add(new WarmStartState.Point(DoubleBits.parse64(TraceJson.text(p, "pairKey", at), at + ".pairKey"),
                    (int) TraceJson.integer(p, "featureId", at), TraceJson.exact(p, "normalImpulse", at),
                    TraceJson.exact(p, "tangentImpulse", at), p.path("anchored").asBoolean(),
                    TraceJson.exact(p, "anchorAx", at), TraceJson.exact(p, "anchorAy", at),
                    TraceJson.exact(p, "anchorBx", at), TraceJson.exact(p, "anchorBy", at)));
        }
        DynamicsState dynamics = new DynamicsState(bodyStates, connectorStates,
                (int) TraceJson.integer(world, "nextBodyId", where), (int) TraceJson.integer(world, "nextConnectorId", where),
                readJoints(world, joints, where));
        return new WorldState(dynamics, WarmStartState.of(points), TraceJson.integer(world, "updateCount", where),
                TraceJson.exact(world, "timeBase", where), TraceJson.integer(world, "timeBaseCount", where),
                TraceJson.exact(world, "timeDeltaT", where),
                DoubleBits.parse64(TraceJson.text(world, "stateHash", where), where + ".stateHash"),
                ConfigJson.read(TraceJson.child(world, "config", where), where + ".config"));
    }

    private static JointsState readJoints(JsonNode world, IntFunction<Joint> joints, String where) {
        if (!world.has("joints")) {
            return JointsState.EMPTY;
        }
        List<JointState> states = new ArrayList<>();
        for (JsonNode j : array(world, "joints", where)) {
            String at = where + ".joints[" + states.size() + "]";
            int id = (int) TraceJson.integer(j, "id", at);
            Joint joint = joints.apply(id);
            if (joint == null) {
                throw new TraceFormatException(at + ".id " + id + " names no joint of the rebuilt simulation");
            }
            JsonNode impulses = j.path("impulseBits");
            double[] values = new double[impulses.size()];
            if (values.length != joint.impulses().length) {
                throw new TraceFormatException(at + ".impulseBits has " + values.length + " values, expected "
                        + joint.impulses().length + " for a " + joint.kind().name().toLowerCase(java.util.Locale.ROOT) + " joint");
            }
            for (int i = 0; i < values.length; i++) {
                values[i] = DoubleBits.parse(impulses.get(i).asText(), at + ".impulseBits[" + i + "]");
            }
            states.add(new JointState(joint, values));
        }
        return new JointsState(states, (int) TraceJson.integer(world, "nextJointId", where),
                TraceJson.exact(world, "jointLastH", where));
    }

    private static BodyState readBody(JsonNode b, IntFunction<Body> bodies, String at) {
        int id = (int) TraceJson.integer(b, "id", at);
        Body body = bodies.apply(id);
        if (body == null) {
            throw new TraceFormatException(at + ".id " + id + " names no body of the rebuilt simulation");
        }
        return new BodyState(body, TraceJson.exact(b, "centerX", at), TraceJson.exact(b, "centerY", at),
                TraceJson.exact(b, "angle", at), TraceJson.exact(b, "vx", at), TraceJson.exact(b, "vy", at),
                TraceJson.exact(b, "angularVelocity", at), TraceJson.exact(b, "pendingForceX", at),
                TraceJson.exact(b, "pendingForceY", at), TraceJson.exact(b, "pendingTorque", at),
                b.path("positionFrozen").asBoolean(), b.path("rotationFrozen").asBoolean(),
                b.path("intangible").asBoolean(), (int) TraceJson.integer(b, "tags", at),
                (int) TraceJson.integer(b, "canCollideWith", at), body.userData(), body.callbacks(),
                b.path("asleep").asBoolean(), b.has("stillTimeBits") ? TraceJson.exact(b, "stillTime", at) : 0.0);
    }

    private static JsonNode array(JsonNode node, String name, String where) {
        JsonNode value = TraceJson.child(node, name, where);
        if (!value.isArray()) {
            throw new TraceFormatException(where + "." + name + " must be an array but was " + value.getNodeType());
        }
        return value;
    }
}
