package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Sliding and rolling on a 30° incline (a static box whose top face passes through the origin),
 * from rest 5 m up the slope, 1.5 s, restitution 0.
 * <ul>
 * <li>sliding: a 0.5 × 0.5 box, μ = 0.2 (below tan 30°, so it slides): a = g(sin θ − μ cos θ);</li>
 * <li>rolling: a disc of radius 0.25, μ = 0.6 (above tan θ / 3, so it rolls without slipping):
 * a = (2/3)·g·sin θ; static friction does no work, so ½m|v|² + ½Iω² + m·g·y is conserved (drift
 * against m·g times the exact height lost over the run).</li>
 * </ul>
 * Error: the largest |distance travelled down the slope − a·t²/2| over the run, after every update
 * (m): measured only at the end, a deviation can pass through zero there and make a coarse setting
 * look exact. Penetration: how far the body reaches below the slope's surface.
 */
final class InclineScene implements Scenario {
    static final double ANGLE = DMath.PI / 6;
    static final double START = 5.0;
    static final double SECONDS = 1.5;
    static final double HALF = 0.25;
    private final boolean rolling;

    private InclineScene(boolean rolling) {
        this.rolling = rolling;
    }

    static InclineScene sliding() {
        return new InclineScene(false);
    }

    static InclineScene rolling() {
        return new InclineScene(true);
    }

    @Override
    public String name() {
        return rolling ? "rolling_incline" : "sliding_incline";
    }

    @Override
    public Trial start(Setting setting) {
        World world = new World(setting.applyTo(WorldConfig.DEFAULT));
        double ux = DMath.cos(ANGLE);
        double uy = DMath.sin(ANGLE);
        double nx = -uy;
        double ny = ux;
        double mu = rolling ? 0.6 : 0.2;
        world.addBody(BodyDef.staticBody(PolygonShape.box(20.0, 0.5)).withPosition(-0.5 * nx, -0.5 * ny)
                .withAngle(ANGLE).withMaterial(0.0, mu));
        double x0 = START * ux + HALF * nx;
        double y0 = START * uy + HALF * ny;
        BodyDef def = rolling ? BodyDef.dynamic(CircleShape.of(HALF)) : BodyDef.dynamic(PolygonShape.box(HALF, HALF));
        Body body = world.addBody(def.withPosition(x0, y0).withAngle(rolling ? 0.0 : ANGLE).withMaterial(0.0, mu));
        double g = -WorldConfig.DEFAULT_GRAVITY.y();
        double a = rolling ? 2.0 / 3.0 * g * uy : g * (uy - mu * ux);
        PolygonShape box = PolygonShape.box(HALF, HALF);
        double scale = body.mass() * g * 0.5 * a * SECONDS * SECONDS * uy;
        return new ClosedFormTrial(world, SECONDS) {
            private double deepest;
            private double drift;
            private double worst;

            @Override
            void observe(double t) {
                double along = (x0 - body.positionX()) * ux + (y0 - body.positionY()) * uy;
                worst = Math.max(worst, Math.abs(along - 0.5 * a * t * t));
                double c = body.angleCos();
                double s = body.angleSin();
                if (rolling) {
                    deepest = Math.max(deepest, HALF - (body.positionX() * nx + body.positionY() * ny));
                    double e = 0.5 * body.mass() * (square(body.velocityX()) + square(body.velocityY()))
                            + 0.5 * body.inertia() * square(body.angularVelocity())
                            + body.mass() * g * (body.positionY() - y0);
                    drift = Math.max(drift, Math.abs(e) / scale);
                } else {
                    for (int i = 0; i < box.vertexCount(); i++) {
                        double vx = body.positionX() + c * box.vertexX(i) - s * box.vertexY(i);
                        double vy = body.positionY() + s * box.vertexX(i) + c * box.vertexY(i);
                        deepest = Math.max(deepest, -(vx * nx + vy * ny));
                    }
                }
            }

            @Override
            double error() {
                return worst;
            }

            @Override
            double energyDrift() {
                return rolling ? drift : Double.NaN;
            }

            @Override
            double penetration() {
                return deepest;
            }
        };
    }
}
