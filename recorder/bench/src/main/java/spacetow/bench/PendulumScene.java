package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.geometry.CircleShape;
import crappy.math.DMath;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Pendulum on a connector: a 1 kg bob on a stiff connector (k = 1e5 N/m, natural length 1 m) from a
 * static pivot, released at rest at θ0 = 0.3 rad, 10 s (about five swings). Exact period of the
 * rigid pendulum of length L = 1 + m·g/k (the length under the bob's weight): T = 4√(L/g)·K(sin(θ0/2)),
 * K the complete elliptic integral of the first kind (by the arithmetic–geometric mean). The
 * connector's stretch changes with the swing, an effect of order (ω_pendulum/ω_radial)² ≈ 1e-4,
 * which sets the floor of this error. Error: |measured − exact| / exact, the period measured between
 * the first and last upward zero crossings of x (linear interpolation within the update). Energy
 * ½m|v|² + m·g·y + ½k(d − 1)² against m·g·L(1 − cos θ0).
 */
final class PendulumScene implements Scenario {
    static final double K = 1e5;
    static final double THETA0 = 0.3;

    @Override
    public String name() {
        return "pendulum";
    }

    @Override
    public String errorKind() {
        return "relative_period";
    }

    /** Exact period of a rigid pendulum of length {@code length} released at {@code theta0}. */
    static double exactPeriod(double length, double g, double theta0) {
        double k = DMath.sin(theta0 / 2);
        double a = 1.0;
        double b = Math.sqrt(1 - k * k);
        for (int i = 0; i < 20; i++) {
            double m = 0.5 * (a + b);
            b = Math.sqrt(a * b);
            a = m;
        }
        double ellipticK = DMath.PI / (2 * a);
        return 4 * Math.sqrt(length / g) * ellipticK;
    }

    @Override
    public Trial start(Setting setting) {
        World world = new World(setting.applyTo(WorldConfig.DEFAULT));
        double g = -WorldConfig.DEFAULT_GRAVITY.y();
        Body pivot = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)).withTags(0, 0));
        double length = 1.0 + g / K;
        Body bob = world.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withDensity(1.0 / (Math.PI * 0.01))
                .withPosition(length * DMath.sin(THETA0), -length * DMath.cos(THETA0)).withTags(0, 0));
        world.addConnector(ConnectorDef.between(pivot, bob, K).withNaturalLength(1.0));
        double scale = bob.mass() * g * length * (1 - DMath.cos(THETA0));
        double energy0 = -bob.mass() * g * length * DMath.cos(THETA0) + 0.5 * K * ClosedFormTrial.square(length - 1.0);
        double exact = exactPeriod(length, g, THETA0);
        return new ClosedFormTrial(world, 10.0) {
            private double previousX = bob.positionX();
            private double previousT;
            private double first = Double.NaN;
            private double last = Double.NaN;
            private int crossings;
            private double drift;

            @Override
            void observe(double t) {
                double x = bob.positionX();
                if (previousX < 0.0 && x >= 0.0) {
                    double crossing = previousT + (t - previousT) * (-previousX) / (x - previousX);
                    if (crossings == 0) {
                        first = crossing;
                    }
                    last = crossing;
                    crossings++;
                }
                previousX = x;
                previousT = t;
                double d = Math.sqrt(square(bob.positionX()) + square(bob.positionY()));
                double e = 0.5 * bob.mass() * (square(bob.velocityX()) + square(bob.velocityY()))
                        + bob.mass() * g * bob.positionY() + 0.5 * K * square(d - 1.0);
                drift = Math.max(drift, Math.abs(e - energy0) / scale);
            }

            @Override
            double error() {
                if (crossings < 2) {
                    return Double.POSITIVE_INFINITY;
                }
                return Math.abs((last - first) / (crossings - 1) - exact) / exact;
            }

            @Override
            double energyDrift() {
                return drift;
            }
        };
    }
}
