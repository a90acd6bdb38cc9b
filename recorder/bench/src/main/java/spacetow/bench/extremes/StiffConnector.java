package spacetow.bench.extremes;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.Truncation;
import crappy.geometry.CircleShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.NonFiniteStateException;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Stiff connectors on small masses: a disc of mass m (density 1) on an undamped connector of
 * stiffness k and natural length 1 to a static anchor, released from a stretch of 0.01, no gravity,
 * semi-implicit Euler, 100 iterations per 0.02 s update and a chosen sub-step count; untruncated
 * or with the standard rule clamped at ±10. The exact answer is an oscillation of amplitude 0.01
 * about length 1 at ω = √(k/m); semi-implicit Euler stays bounded exactly when h·ω < 2 (h the
 * sub-step), and then its orbit is the ellipse ω²x² + v² − h·ω²·x·v = ω²x₀², whose largest |x| is
 * x₀/√(1 − (hω/2)²): the closed-form bound for the measured peak (sampled at the end of each
 * update, so it may fall short of the bound when those instants miss the orbit's extreme). Figure:
 * the largest |d − 1| reached at the end of an update, over 0.01, and, when the state stops being finite, the
 * update and field the world reports.
 */
public final class StiffConnector {
    /** Initial stretch. */
    public static final double STRETCH = 0.01;
    /** Clamp of the truncated variant. */
    public static final double LIMIT = 10.0;

    /**
     * Peak amplitude over the initial one (1 = exact), and the world's report when a value stopped
     * being finite ({@code null} otherwise).
     */
    public record Result(double mass, double k, int substeps, boolean truncated, double hOmega, double amplitudeRatio,
            String failure) {
        /** The untruncated closed-form peak x₀/√(1 − (hω/2)²) over x₀; infinite from h·ω = 2 on. */
        public double expectedRatio() {
            double q = hOmega / 2;
            return q < 1 ? 1 / Math.sqrt(1 - q * q) : Double.POSITIVE_INFINITY;
        }

        public boolean blewUp() {
            return failure != null || !(amplitudeRatio < 10);
        }
    }

    private StiffConnector() {
    }

    /** The smallest sub-step count with h·√(k/m) < 2 at {@code iterations} per {@code deltaT}. */
    public static int stableSubsteps(double mass, double k, double deltaT, int iterations) {
        double omega = Math.sqrt(k / mass);
        return (int) Math.floor(deltaT * omega / (2.0 * iterations)) + 1;
    }

    /** The smallest sub-step count with h·√(k/m) <= 1: peak amplitude at most 1/√0.75 ≈ 1.155 times the true one. */
    public static int accurateSubsteps(double mass, double k, double deltaT, int iterations) {
        double omega = Math.sqrt(k / mass);
        return Math.max(1, (int) Math.ceil(deltaT * omega / iterations));
    }

    /** Runs {@code updates} updates. */
    public static Result run(double mass, double k, int substeps, boolean truncated, int updates) {
        WorldConfig config = WorldConfig.DEFAULT.withGravity(0, 0).withSubsteps(substeps);
        World world = new World(config);
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.01)).withTags(0, 0));
        Body disc = world.addBody(BodyDef.dynamic(CircleShape.of(Math.sqrt(mass / DMath.PI)))
                .withPosition(1 + STRETCH, 0).withTags(0, 0));
        world.addConnector(ConnectorDef.between(anchor, disc, k).withAnchors(Vec2.ZERO, Vec2.ZERO).withNaturalLength(1)
                .withTruncation(truncated ? Truncation.standard(LIMIT) : Truncation.none()));
        double hOmega = config.substepDeltaT() * Math.sqrt(k / disc.mass());
        double peak = 0;
        try {
            for (int u = 0; u < updates; u++) {
                world.update();
                double d = Math.sqrt(disc.centerOfMassX() * disc.centerOfMassX() + disc.centerOfMassY() * disc.centerOfMassY());
                peak = Math.max(peak, Math.abs(d - 1));
            }
        } catch (NonFiniteStateException e) {
            return new Result(disc.mass(), k, substeps, truncated, hOmega, Double.POSITIVE_INFINITY, e.getMessage());
        }
        return new Result(disc.mass(), k, substeps, truncated, hOmega, peak / STRETCH, null);
    }
}
