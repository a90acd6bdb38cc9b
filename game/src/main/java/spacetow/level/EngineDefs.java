package spacetow.level;

import crappy.dynamics.Body;
import crappy.dynamics.BodyType;
import crappy.dynamics.DistanceJointDef;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.RevoluteJointDef;
import crappy.dynamics.Truncation;
import crappy.dynamics.WeldJointDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.world.WorldConfig;
import java.util.Locale;
import java.util.function.DoubleUnaryOperator;

/**
 * Translates checked file definitions into the engine's own: shapes, body types, joints, truncation
 * rules, integrators, impulse timings, world configuration (contact and sleep settings included).
 * Nothing here can fail for a definition {@link SceneReader} accepted.
 */
public final class EngineDefs {
    private EngineDefs() {
    }

    public static Shape shape(ShapeDef def) {
        if (def instanceof ShapeDef.Circle c) {
            return new CircleShape(c.center(), c.radius());
        }
        if (def instanceof ShapeDef.Edge e) {
            return new EdgeShape(e.start(), e.end(), e.depth());
        }
        if (def instanceof ShapeDef.Line l) {
            return new LineShape(l.start(), l.end());
        }
        return PolygonShape.of(((ShapeDef.Polygon) def).vertices());
    }

    public static BodyType bodyType(BodyKind kind) {
        return switch (kind) {
            case STATIC -> BodyType.STATIC;
            case DYNAMIC -> BodyType.DYNAMIC;
            case KINEMATIC -> BodyType.KINEMATIC;
        };
    }

    public static DoubleUnaryOperator truncation(TruncationDef def) {
        return switch (def.rule()) {
            case "zero" -> Truncation.zero();
            case "standard" -> Truncation.standard(def.limit());
            case "tanh" -> Truncation.tanh(def.limit());
            case "partialTanh" -> Truncation.partialTanh(def.limit(), def.safe());
            default -> Truncation.none();
        };
    }

    /** The engine's definition of a checked joint between {@code a} and {@code b}. */
    public static crappy.dynamics.JointDef joint(JointDef def, Body a, Body b) {
        return switch (def.kind()) {
            case REVOLUTE -> new RevoluteJointDef(a, b, def.anchor(), def.limited(), def.lowerAngle(), def.upperAngle(),
                    def.motor(), def.motorSpeed(), def.maxMotorTorque(), def.collide());
            case DISTANCE -> new DistanceJointDef(a, b, def.anchorA(), def.anchorB(), def.length(), def.frequency(),
                    def.dampingRatio(), def.collide());
            case WELD -> new WeldJointDef(a, b, def.anchor(), def.collide());
        };
    }

    public static WorldConfig worldConfig(WorldDef def) {
        Integrator integrator = def.integrator() == null ? WorldConfig.DEFAULT_INTEGRATOR : integrator(def.integrator());
        return new WorldConfig(def.gravity(), def.deltaT(), def.iterations(), def.substeps(), integrator,
                def.contacts(), def.sleep());
    }

    /** The integrator a file names, e.g. {@code "semiImplicitEuler"} for SEMI_IMPLICIT_EULER; null if none. */
    static Integrator integrator(String fileName) {
        for (Integrator integrator : Integrator.values()) {
            if (integratorName(integrator).equals(fileName)) {
                return integrator;
            }
        }
        return null;
    }

    /** SEMI_IMPLICIT_EULER is written {@code semiImplicitEuler}. */
    static String integratorName(Integrator integrator) {
        return camelCase(integrator.name());
    }

    /** The impulse timing a file names, e.g. {@code "thisIteration"} for THIS_ITERATION; null if none. */
    static ImpulseTiming timing(String fileName) {
        for (ImpulseTiming timing : ImpulseTiming.values()) {
            if (timingName(timing).equals(fileName)) {
                return timing;
            }
        }
        return null;
    }

    /** THIS_ITERATION is written {@code thisIteration}, in the style of the integrator names. */
    static String timingName(ImpulseTiming timing) {
        return camelCase(timing.name());
    }

    static String timingNames() {
        StringBuilder sb = new StringBuilder();
        for (ImpulseTiming timing : ImpulseTiming.values()) {
            sb.append(sb.length() == 0 ? "" : ", ").append(timingName(timing));
        }
        return sb.toString();
    }

    /** An enum constant's name as files write it: lower camel case, SEMI_IMPLICIT_EULER is semiImplicitEuler. */
    private static String camelCase(String constant) {
        StringBuilder sb = new StringBuilder();
        boolean upper = false;
        for (char c : constant.toLowerCase(Locale.ROOT).toCharArray()) {
            if (c == '_') {
                upper = true;
            } else {
                sb.append(upper ? Character.toUpperCase(c) : c);
                upper = false;
            }
        }
        return sb.toString();
    }

    static String integratorNames() {
        StringBuilder sb = new StringBuilder();
        for (Integrator integrator : Integrator.values()) {
            sb.append(sb.length() == 0 ? "" : ", ").append(integratorName(integrator));
        }
        return sb.toString();
    }
}
