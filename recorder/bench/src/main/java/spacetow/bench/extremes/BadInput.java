package spacetow.bench.extremes;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.NonFiniteStateException;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import java.util.function.DoubleUnaryOperator;

/**
 * Degenerate and non-finite input, and a non-finite value arising inside an update. Each case
 * records the message the engine gives, so the report shows exactly what a user reads.
 */
public final class BadInput {
    /** One case: what was tried and the message it was refused with ({@code null} when it was accepted). */
    public record Case(String attempt, String message) {
        public boolean refused() {
            return message != null;
        }
    }

    private BadInput() {
    }

    /** Degenerate shapes and a zero-mass body. */
    public static List<Case> degenerate() {
        List<Case> cases = new ArrayList<>();
        cases.add(attempt("zero-length edge", () -> new EdgeShape(new Vec2(1, 2), new Vec2(1, 2), 0)));
        cases.add(attempt("zero-length line", () -> new LineShape(new Vec2(0, 0), new Vec2(0, 0))));
        cases.add(attempt("polygon with coincident vertices",
                () -> PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(1, 0), new Vec2(1, 0), new Vec2(0, 1)))));
        cases.add(attempt("polygon with collinear vertices",
                () -> PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(1, 0), new Vec2(2, 0)))));
        cases.add(attempt("square with a collinear extra vertex",
                () -> PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(1, 0), new Vec2(2, 0), new Vec2(2, 2),
                        new Vec2(0, 2)))));
        cases.add(attempt("zero-radius circle", () -> CircleShape.of(0)));
        cases.add(attempt("dynamic body of zero mass (density 0)",
                () -> BodyDef.dynamic(PolygonShape.box(1, 1)).withDensity(0)));
        cases.add(attempt("dynamic edge (no mass)",
                () -> BodyDef.dynamic(new EdgeShape(new Vec2(0, 0), new Vec2(1, 0), 0))));
        return cases;
    }

    /** NaN and infinite values supplied through the API. */
    public static List<Case> nonFiniteInput() {
        World world = new World();
        Body body = world.addBody(BodyDef.dynamic(CircleShape.of(1)));
        Body other = world.addBody(BodyDef.dynamic(CircleShape.of(1)).withPosition(3, 0));
        List<Case> cases = new ArrayList<>();
        cases.add(attempt("body position NaN", () -> BodyDef.dynamic(CircleShape.of(1)).withPosition(Double.NaN, 0)));
        cases.add(attempt("body velocity infinite",
                () -> BodyDef.dynamic(CircleShape.of(1)).withVelocity(0, Double.POSITIVE_INFINITY)));
        cases.add(attempt("setTransform NaN", () -> body.setTransform(0, Double.NaN, 0)));
        cases.add(attempt("setVelocity infinite", () -> body.setVelocity(Double.NEGATIVE_INFINITY, 0)));
        cases.add(attempt("setAngularVelocity NaN", () -> body.setAngularVelocity(Double.NaN)));
        cases.add(attempt("applyForce NaN", () -> body.applyForce(Double.NaN, 0)));
        cases.add(attempt("applyForce infinite", () -> body.applyForce(0, Double.POSITIVE_INFINITY)));
        cases.add(attempt("applyTorque infinite", () -> body.applyTorque(Double.POSITIVE_INFINITY)));
        cases.add(attempt("applyImpulse NaN", () -> body.applyImpulse(Double.NaN, Double.NaN)));
        cases.add(attempt("connector stiffness infinite",
                () -> ConnectorDef.between(body, other, Double.POSITIVE_INFINITY)));
        cases.add(attempt("gravity NaN", () -> WorldConfig.DEFAULT.withGravity(Double.NaN, 0)));
        cases.add(attempt("deltaT infinite", () -> WorldConfig.DEFAULT.withDeltaT(Double.POSITIVE_INFINITY)));
        return cases;
    }

    /**
     * Non-finite values arising inside updates: a connector of k = 10⁷ on a 1 g disc at the default
     * 2 sub-steps (h·ω = 10, far past semi-implicit Euler's bound of 2), and a truncation rule that
     * returns NaN. The message is the world's {@link NonFiniteStateException}; the case also records
     * which update the published snapshot still shows afterwards.
     */
    public static List<Case> nonFiniteInside() {
        List<Case> cases = new ArrayList<>();
        cases.add(inside("k = 1e7 connector on a 1 g disc, 2 sub-steps", 1e7, x -> x));
        cases.add(inside("truncation rule returning NaN after 0.1 s", 100, new NaNAfter(1000)));
        return cases;
    }

    private static Case inside(String what, double k, DoubleUnaryOperator rule) {
        World world = new World(WorldConfig.DEFAULT.withGravity(0, 0));
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.01)).withTags(0, 0));
        Body disc = world.addBody(BodyDef.dynamic(CircleShape.of(Math.sqrt(1e-3 / DMath.PI))).withPosition(1.01, 0)
                .withTags(0, 0));
        world.addConnector(ConnectorDef.between(anchor, disc, k).withAnchors(Vec2.ZERO, Vec2.ZERO).withNaturalLength(1)
                .withTruncation(rule));
        try {
            for (int u = 0; u < 1000; u++) {
                world.update();
            }
        } catch (NonFiniteStateException e) {
            return new Case(what, e.getMessage() + "; snapshot still shows update " + world.snapshot().updateCount()
                    + " with finite state hash " + Long.toHexString(world.snapshot().stateHash()));
        }
        return new Case(what, null);
    }

    /** A rule that is the identity for its first {@code calls} evaluations, then NaN. */
    private static final class NaNAfter implements DoubleUnaryOperator {
        private final int calls;
        private int seen;

        NaNAfter(int calls) {
            this.calls = calls;
        }

        @Override
        public double applyAsDouble(double x) {
            return seen++ < calls ? x : Double.NaN;
        }
    }

    private static Case attempt(String what, Runnable action) {
        try {
            action.run();
            return new Case(what, null);
        } catch (IllegalArgumentException e) {
            return new Case(what, e.getMessage());
        }
    }
}
