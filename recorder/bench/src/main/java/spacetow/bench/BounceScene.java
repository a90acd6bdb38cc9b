package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Bouncing ball: a disc of radius 0.25 with restitution 0.8, no friction, dropped from rest with a
 * 2 m gap above a static floor (restitution 0), 1.5 s. Exact: the first bounce rises to a gap of
 * e²·h = 1.28 m. Error: |apex gap − e²h| / e²h, the apex being the highest point between the
 * first bounce and the end of the run, each update's state carried to the top of its free flight
 * (gap + vy²/(2g) while rising): the updates' ends miss the top by up to g·(deltaT/2)²/2, 4e-4 of
 * e²h at deltaT 0.02, which would otherwise hide every error below that.
 */
final class BounceScene implements Scenario {
    static final double RADIUS = 0.25;
    static final double RESTITUTION = 0.8;
    static final double DROP = 2.0;

    @Override
    public String name() {
        return "bounce";
    }

    @Override
    public String errorKind() {
        return "relative_height";
    }

    @Override
    public Trial start(Setting setting) {
        World world = new World(setting.applyTo(WorldConfig.DEFAULT));
        world.addBody(BodyDef.staticBody(PolygonShape.box(5.0, 0.5)).withPosition(0.0, -0.5).withMaterial(0.0, 0.0));
        Body ball = world.addBody(BodyDef.dynamic(CircleShape.of(RADIUS)).withPosition(0.0, RADIUS + DROP)
                .withMaterial(RESTITUTION, 0.0));
        double expected = RESTITUTION * RESTITUTION * DROP;
        double g = -world.config().gravity().y();
        return new ClosedFormTrial(world, 1.5) {
            private boolean bounced;
            private double apex = Double.NEGATIVE_INFINITY;
            private double deepest;

            @Override
            void observe(double t) {
                double gap = ball.positionY() - RADIUS;
                deepest = Math.max(deepest, -gap);
                bounced |= ball.velocityY() > 0.0;
                if (bounced) {
                    double rise = ball.velocityY() > 0.0 ? ball.velocityY() * ball.velocityY() / (2.0 * g) : 0.0;
                    apex = Math.max(apex, gap + rise);
                }
            }

            @Override
            double error() {
                return bounced ? Math.abs(apex - expected) / expected : Double.POSITIVE_INFINITY;
            }

            @Override
            double penetration() {
                return deepest;
            }
        };
    }
}
