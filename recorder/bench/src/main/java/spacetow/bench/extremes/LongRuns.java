package spacetow.bench.extremes;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.Integrator;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Long runs. Resting: a unit box (density 1, friction 0.3) placed touching a static ground box under
 * gravity (0, -9.81); the answer is that it never moves. Figures: the largest sideways creep of its
 * centre, the largest vertical distance from where it settles (the solver's slop below the
 * surface), and the largest tilt, over the whole run.
 *
 * <p>Spring: a disc of mass 1 on an undamped connector (k = 100, so ω = 10 rad/s) to a static
 * anchor, released from a stretch of 0.1, no gravity. Semi-implicit Euler conserves a modified
 * energy exactly, so the true energy E stays within [E₀/(1 + hω/2), E₀/(1 − hω/2)] for ever (h the
 * sub-step). RK4 and improved Euler scale the energy by an exact factor per sub-step: with
 * x = hω, |1 + ix − x²/2|² = 1 + x⁴/4 for improved Euler (it grows without bound) and
 * 1 − x⁶/72 + x⁸/576 for RK4 (it decays). Figure: the range of E/E₀ over the run, beside the
 * closed-form range after n sub-steps.
 */
public final class LongRuns {
    /** Spring stiffness of the long spring run. */
    public static final double SPRING_K = 100;
    /** Initial stretch of the long spring run. */
    public static final double SPRING_STRETCH = 0.1;

    /** Resting box figures (units and radians), maxima over the run. */
    public record RestResult(WorldConfig config, long updates, double creep, double settle, double tilt) {
    }

    /** Energy range of the spring run, and the bound semi-implicit Euler guarantees. */
    public record SpringResult(WorldConfig config, long updates, double minEnergyRatio, double maxEnergyRatio,
            double boundLow, double boundHigh, double expectedLow, double expectedHigh) {
    }

    private LongRuns() {
    }

    /** {@code updates} updates of the resting box with {@code config}. */
    public static RestResult rest(WorldConfig config, long updates) {
        World world = new World(config);
        world.addBody(BodyDef.staticBody(PolygonShape.box(5, 0.5)).withPosition(0, -0.5));
        Body box = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 0.5));
        double creep = 0;
        double settle = 0;
        double tilt = 0;
        for (long u = 0; u < updates; u++) {
            world.update();
            creep = Math.max(creep, Math.abs(box.centerOfMassX()));
            settle = Math.max(settle, Math.abs(box.centerOfMassY() - 0.5));
            tilt = Math.max(tilt, Math.abs(box.angle()));
        }
        return new RestResult(config, updates, creep, settle, tilt);
    }

    /** {@code updates} updates of the undamped spring with {@code config} (its gravity is ignored). */
    public static SpringResult spring(WorldConfig config, long updates) {
        WorldConfig cfg = config.withGravity(0, 0);
        World world = new World(cfg);
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.01)).withTags(0, 0));
        Body disc = world.addBody(BodyDef.dynamic(CircleShape.of(Math.sqrt(1 / DMath.PI)))
                .withPosition(1 + SPRING_STRETCH, 0).withTags(0, 0));
        world.addConnector(ConnectorDef.between(anchor, disc, SPRING_K).withAnchors(Vec2.ZERO, Vec2.ZERO)
                .withNaturalLength(1));
        double m = disc.mass();
        double e0 = 0.5 * SPRING_K * SPRING_STRETCH * SPRING_STRETCH;
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (long u = 0; u < updates; u++) {
            world.update();
            double x = disc.centerOfMassX();
            double y = disc.centerOfMassY();
            double stretch = Math.sqrt(x * x + y * y) - 1;
            double v2 = disc.velocityX() * disc.velocityX() + disc.velocityY() * disc.velocityY();
            double e = (0.5 * SPRING_K * stretch * stretch + 0.5 * m * v2) / e0;
            lo = Math.min(lo, e);
            hi = Math.max(hi, e);
        }
        double hw = cfg.substepDeltaT() * Math.sqrt(SPRING_K / m);
        double low = 1 / (1 + hw / 2);
        double high = 1 / (1 - hw / 2);
        double substeps = (double) updates * cfg.iterations() * cfg.substeps();
        double x2 = hw * hw;
        return switch (cfg.integrator()) {
            case SEMI_IMPLICIT_EULER -> new SpringResult(cfg, updates, lo, hi, low, high, low, high);
            case IMPROVED_EULER -> new SpringResult(cfg, updates, lo, hi, low, high, 1,
                    DMath.exp(substeps * DMath.log(1 + x2 * x2 / 4)));
            case RK4 -> new SpringResult(cfg, updates, lo, hi, low, high,
                    DMath.exp(substeps * DMath.log(1 - x2 * x2 * x2 / 72 + x2 * x2 * x2 * x2 / 576)), 1);
        };
    }

    /** The configuration of the long runs in {@code spacetow bench extremes}: 10 iterations of 1 sub-step per 0.02 s. */
    public static WorldConfig fastConfig(Integrator integrator) {
        return new WorldConfig(WorldConfig.DEFAULT_GRAVITY, 0.02, 10, 1, integrator);
    }
}
