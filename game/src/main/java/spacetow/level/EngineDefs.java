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
            case "partial-tanh" -> Truncation.partialTanh(def.limit(), def.safe());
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

    /** The integrator a file names ({@code "semi-implicit-euler"}, or an older spelling, {@link EnumNames}); null if none. */
    static Integrator integrator(String fileName) {
        return EnumNames.parse(Integrator.class, fileName);
    }

    /** SEMI_IMPLICIT_EULER is written {@code semi-implicit-euler}. */
    static String integratorName(Integrator integrator) {
        return EnumNames.kebab(integrator);
    }

    /** The impulse timing a file names ({@code "this-iteration"}, or an older spelling); null if none. */
    static ImpulseTiming timing(String fileName) {
        return EnumNames.parse(ImpulseTiming.class, fileName);
    }

    /** THIS_ITERATION is written {@code this-iteration}. */
    static String timingName(ImpulseTiming timing) {
        return EnumNames.kebab(timing);
    }

    static String timingNames() {
        return EnumNames.names(ImpulseTiming.class);
    }

    static String integratorNames() {
        return EnumNames.names(Integrator.class);
    }
}
