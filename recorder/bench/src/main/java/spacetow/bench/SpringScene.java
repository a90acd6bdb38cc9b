package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.geometry.CircleShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Spring oscillator: a 1 kg disc on a connector (k = 100 N/m, natural length 1 m, damping c) to a
 * static anchor, no gravity, released at rest 0.5 m beyond the natural length; 5 s (about eight
 * periods). Neither body collides with anything. Exact: with ω = √(k/m) and γ = c/(2m),
 * x(t) − L = A·e^{−γt}(cos ω_d t + (γ/ω_d) sin ω_d t), ω_d = √(ω² − γ²). Error: the largest
 * deviation from it over the run (m). Undamped, the energy ½m|v|² + ½k(d − L)² must stay at
 * ½kA²; its drift is measured against that.
 */
final class SpringScene implements Scenario {
    static final double K = 100.0;
    static final double LENGTH = 1.0;
    static final double AMPLITUDE = 0.5;
    private final String name;
    private final double damping;

    private SpringScene(String name, double damping) {
        this.name = name;
        this.damping = damping;
    }

    static SpringScene undamped() {
        return new SpringScene("spring", 0.0);
    }

    /** c = 2 N·s/m: damping ratio 0.1. */
    static SpringScene damped() {
        return new SpringScene("damped_spring", 2.0);
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public Trial start(Setting setting) {
        World world = new World(setting.applyTo(WorldConfig.DEFAULT.withGravity(0.0, 0.0)));
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)).withTags(0, 0));
        Body mass = world.addBody(BodyDef.dynamic(CircleShape.of(0.1)).withDensity(1.0 / (Math.PI * 0.01))
                .withPosition(LENGTH + AMPLITUDE, 0.0).withTags(0, 0));
        world.addConnector(ConnectorDef.between(anchor, mass, K).withNaturalLength(LENGTH).withDamping(damping)
                .withAnchors(Vec2.ZERO, Vec2.ZERO));
        double omega = Math.sqrt(K / mass.mass());
        double gamma = damping / (2 * mass.mass());
        double omegaD = Math.sqrt(omega * omega - gamma * gamma);
        double energy0 = 0.5 * K * AMPLITUDE * AMPLITUDE;
        return new ClosedFormTrial(world, 5.0) {
            private double worst;
            private double drift;

            @Override
            void observe(double t) {
                double exact = LENGTH + AMPLITUDE * DMath.exp(-gamma * t)
                        * (DMath.cos(omegaD * t) + gamma / omegaD * DMath.sin(omegaD * t));
                worst = Math.max(worst, Math.sqrt(square(mass.positionX() - exact) + square(mass.positionY())));
                double d = Math.sqrt(square(mass.positionX()) + square(mass.positionY()));
                double e = 0.5 * mass.mass() * (square(mass.velocityX()) + square(mass.velocityY()))
                        + 0.5 * K * square(d - LENGTH);
                drift = Math.max(drift, Math.abs(e - energy0) / energy0);
            }

            @Override
            double error() {
                return worst;
            }

            @Override
            double energyDrift() {
                return damping == 0.0 ? drift : Double.NaN;
            }
        };
    }
}
