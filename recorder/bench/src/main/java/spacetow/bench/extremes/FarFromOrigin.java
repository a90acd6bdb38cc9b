package spacetow.bench.extremes;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Distance from the origin: one scene built around (offset, offset) and run at the default
 * configuration — a box resting on a static box, a ball rolling off it (restitution 0.5), and a
 * bob on a stiff connector (k = 10⁴) swinging from a static pivot. The figure, per body, is the
 * largest difference of its centre of mass (relative to the offset) from the same scene built at
 * the origin, over all updates, in units and in ulps of the offset (the position resolution there:
 * ulp(10⁹) ≈ 1.2·10⁻⁷).
 */
public final class FarFromOrigin {
    /** The bodies compared, in the order of {@link Result#deviations()}. */
    public static final String[] BODIES = {"resting box", "bouncing ball", "pendulum bob"};

    /** Largest deviation per body from the untranslated run (units), and ulp(offset). */
    public record Result(double offset, double[] deviations, double ulp) {
        public double worst() {
            double w = 0;
            for (double d : deviations) {
                w = Math.max(w, d);
            }
            return w;
        }
    }

    private record Scene(World world, Body[] bodies) {
    }

    private FarFromOrigin() {
    }

    /** Runs the scene at {@code offset} and at 0 side by side for {@code updates} updates. */
    public static Result compare(double offset, int updates) {
        Scene far = build(offset);
        Scene near = build(0.0);
        double[] deviations = new double[BODIES.length];
        for (int u = 0; u < updates; u++) {
            far.world().update();
            near.world().update();
            for (int i = 0; i < BODIES.length; i++) {
                Body f = far.bodies()[i];
                Body n = near.bodies()[i];
                double dx = (f.centerOfMassX() - offset) - n.centerOfMassX();
                double dy = (f.centerOfMassY() - offset) - n.centerOfMassY();
                deviations[i] = Math.max(deviations[i], Math.max(Math.abs(dx), Math.abs(dy)));
            }
        }
        return new Result(offset, deviations, Math.ulp(offset));
    }

    private static Scene build(double o) {
        World w = new World(WorldConfig.DEFAULT);
        w.addBody(BodyDef.staticBody(PolygonShape.box(5, 0.5)).withPosition(o, o - 0.5));
        Body box = w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(o - 2, o + 0.5));
        Body ball = w.addBody(BodyDef.dynamic(CircleShape.of(0.25)).withPosition(o + 2, o + 2).withVelocity(0.5, 0)
                .withMaterial(0.5, 0.3));
        Body pivot = w.addBody(BodyDef.staticBody(CircleShape.of(0.05)).withPosition(o, o + 5).withTags(0, 0));
        Body bob = w.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withPosition(o + 1, o + 5).withTags(0, 0));
        w.addConnector(ConnectorDef.between(pivot, bob, 1e4));
        return new Scene(w, new Body[] {box, ball, bob});
    }
}
