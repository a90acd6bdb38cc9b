package spacetow.level;

import crappy.math.Vec2;
import java.util.Map;
import spacetow.input.Echo;

/**
 * Reads a scene file's {@code joints} ({@code docs/scene-format.md#joint}). Every value is checked
 * here, against the engine's bounds, so building the engine's joints from them cannot fail.
 */
final class JointReader {
    private final BodyRefs refs;

    /** Resolves a field naming a body to that body's name (or fails at the field, listing the names). */
    interface BodyRefs {
        String bodyRef(Fields f, String field);
    }

    JointReader(BodyRefs refs) {
        this.refs = refs;
    }

    /** One joint; {@code byName} gives the bodies read so far, for checking that a joint has a dynamic body. */
    JointDef joint(Fields f, Map<String, BodyDef> byName) {
        String kindName = f.string("kind");
        JointDef.Kind kind = null;
        for (JointDef.Kind k : JointDef.Kind.values()) {
            if (k.fileName().equals(kindName)) {
                kind = k;
            }
        }
        if (kind == null) {
            throw f.fail("kind", f.pathOf("kind") + " must be one of revolute, distance, weld but was " + Echo.quote(kindName));
        }
        String a = refs.bodyRef(f, "bodyA");
        String b = refs.bodyRef(f, "bodyB");
        if (a.equals(b)) {
            throw f.fail("bodyB", f.pathOf("bodyB") + " must differ from bodyA but both are " + Echo.quote(a));
        }
        if (byName.get(a).type() != BodyKind.DYNAMIC && byName.get(b).type() != BodyKind.DYNAMIC) {
            throw f.fail("bodyB", f.pathOf("bodyB") + " " + Echo.quote(b) + " and bodyA " + Echo.quote(a)
                    + " are both static or kinematic, expected at least one dynamic body");
        }
        JointDef joint = switch (kind) {
            case REVOLUTE -> revolute(f, a, b);
            case DISTANCE -> distance(f, a, b);
            case WELD -> new JointDef(kind, a, b, f.vec("anchor"), Vec2.ZERO, Vec2.ZERO, false, 0.0, 0.0, false, 0.0,
                    0.0, Double.NaN, 0.0, 0.0, f.bool("collide", false));
        };
        f.finish();
        return joint;
    }

    private JointDef revolute(Fields f, String a, String b) {
        Vec2 anchor = f.vec("anchor");
        boolean limited = f.has("limits");
        double lower = 0.0;
        double upper = 0.0;
        if (limited) {
            Fields limits = f.object("limits");
            lower = limits.number("lower");
            upper = limits.number("upper");
            if (!(lower <= upper)) {
                throw limits.fail("upper", limits.pathOf("upper") + " must be >= lower " + lower + " but was " + upper);
            }
            limits.finish();
        }
        boolean motor = f.has("motor");
        double speed = 0.0;
        double torque = 0.0;
        if (motor) {
            Fields m = f.object("motor");
            speed = m.number("speed");
            torque = m.number("maxTorque", Bound.nonNegative());
            m.finish();
        }
        return new JointDef(JointDef.Kind.REVOLUTE, a, b, anchor, Vec2.ZERO, Vec2.ZERO, limited, lower, upper, motor,
                speed, torque, Double.NaN, 0.0, 0.0, f.bool("collide", false));
    }

    private JointDef distance(Fields f, String a, String b) {
        return new JointDef(JointDef.Kind.DISTANCE, a, b, Vec2.ZERO, f.vec("anchorA", Vec2.ZERO),
                f.vec("anchorB", Vec2.ZERO), false, 0.0, 0.0, false, 0.0, 0.0,
                f.number("length", Double.NaN, Bound.nonNegative()),
                f.number("frequency", 0.0, Bound.nonNegative()),
                f.number("dampingRatio", 0.0, Bound.nonNegative()), f.bool("collide", false));
    }
}
