package spacetow.bench.extremes;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * deltaT from 10⁻⁶ to 0.1 s, at the default 100 iterations of 2 sub-steps, for a fixed number of
 * updates. Three answers known in closed form:
 * <ul>
 *   <li>free fall from rest under g = 9.81: y(t) = y₀ − g·t²/2; semi-implicit Euler with sub-step h
 *       lands exactly g·h·t/2 low, so the relative error g·h·t/2 ÷ g·t²/2 = h/t = 1/(200·updates)
 *       whatever deltaT is;</li>
 *   <li>a unit box placed touching the ground stays put: it sinks at most the slop (0.0005) and has
 *       no vertical speed;</li>
 *   <li>an undamped spring (m = 1, k = 100) keeps E/E₀ within [1/(1 + hω/2), 1/(1 − hω/2)].</li>
 * </ul>
 */
public final class DeltaTRange {
    /** The deltaT values of the study. */
    public static final double[] DELTA_TS = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 2e-2, 5e-2, 1e-1};

    /** Figures at one deltaT. */
    public record Result(double deltaT, long updates, double fallRelativeError, double fallExpectedRelativeError,
            double boxSink, double boxVerticalSpeed, double springEnergyDeviation, double springBound) {
    }

    private DeltaTRange() {
    }

    public static Result run(double deltaT, int updates) {
        WorldConfig config = WorldConfig.DEFAULT.withDeltaT(deltaT);
        World world = new World(config);
        world.addBody(BodyDef.staticBody(PolygonShape.box(50, 0.5)).withPosition(0, -0.5));
        Body box = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 0.5));
        Body fall = world.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withPosition(20, 100).withTags(0, 0));
        World springWorld = new World(config.withGravity(0, 0));
        Body anchor = springWorld.addBody(BodyDef.staticBody(CircleShape.of(0.01)).withTags(0, 0));
        Body disc = springWorld.addBody(BodyDef.dynamic(CircleShape.of(Math.sqrt(1 / DMath.PI))).withPosition(1.1, 0)
                .withTags(0, 0));
        springWorld.addConnector(ConnectorDef.between(anchor, disc, 100).withAnchors(Vec2.ZERO, Vec2.ZERO)
                .withNaturalLength(1));
        double e0 = 0.5 * 100 * 0.01;
        double worstEnergy = 0;
        double sink = 0;
        double speed = 0;
        for (int u = 0; u < updates; u++) {
            world.update();
            springWorld.update();
            sink = Math.max(sink, 0.5 - box.centerOfMassY());
            speed = Math.max(speed, Math.abs(box.velocityY()));
            double x = disc.centerOfMassX() - 1;
            double e = (0.5 * 100 * x * x + 0.5 * disc.mass() * disc.velocityX() * disc.velocityX()) / e0;
            worstEnergy = Math.max(worstEnergy, Math.abs(e - 1));
        }
        double t = world.time();
        double drop = 0.5 * 9.81 * t * t;
        double fallError = Math.abs((100 - fall.centerOfMassY()) - drop) / drop;
        double hw = config.substepDeltaT() * Math.sqrt(100 / disc.mass());
        return new Result(deltaT, updates, fallError, config.substepDeltaT() / t, sink, speed, worstEnergy,
                1 / (1 - hw / 2) - 1);
    }
}
