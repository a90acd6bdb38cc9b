package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Free fall and projectile: a 1 kg disc launched from the origin at v0 under gravity (0, −9.81), no
 * contacts. Exact: p(t) = v0·t + g·t²/2. Error: distance from the exact position at the end (m).
 * Energy ½m|v|² + m·g·y must stay at its start value; drift is measured against the scene's energy
 * scale (free fall: m·g times the drop; projectile: the launch kinetic energy).
 */
final class BallisticScene implements Scenario {
    private final String name;
    private final double vx0;
    private final double vy0;
    private final double seconds;

    private BallisticScene(String name, double vx0, double vy0, double seconds) {
        this.name = name;
        this.vx0 = vx0;
        this.vy0 = vy0;
        this.seconds = seconds;
    }

    /** Dropped from rest, 2 s (19.6 m). */
    static BallisticScene freeFall() {
        return new BallisticScene("free_fall", 0.0, 0.0, 2.0);
    }

    /** Launched at (6, 8) m/s, 1.6 s (just before it comes back to its launch height). */
    static BallisticScene projectile() {
        return new BallisticScene("projectile", 6.0, 8.0, 1.6);
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public Trial start(Setting setting) {
        World world = new World(setting.applyTo(WorldConfig.DEFAULT));
        Body ball = world.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withDensity(1.0 / (Math.PI * 0.01))
                .withVelocity(vx0, vy0));
        double g = -WorldConfig.DEFAULT_GRAVITY.y();
        double speed2 = vx0 * vx0 + vy0 * vy0;
        double scale = speed2 > 0 ? 0.5 * ball.mass() * speed2 : ball.mass() * g * 0.5 * g * seconds * seconds;
        return new ClosedFormTrial(world, seconds) {
            private double drift;

            @Override
            void observe(double t) {
                double e = 0.5 * ball.mass() * (square(ball.velocityX()) + square(ball.velocityY()))
                        + ball.mass() * g * ball.positionY();
                drift = Math.max(drift, Math.abs(e - 0.5 * ball.mass() * speed2) / scale);
            }

            @Override
            double error() {
                double t = world.time();
                double x = vx0 * t;
                double y = vy0 * t - 0.5 * g * t * t;
                return Math.sqrt(square(ball.positionX() - x) + square(ball.positionY() - y));
            }

            @Override
            double energyDrift() {
                return drift;
            }
        };
    }
}
