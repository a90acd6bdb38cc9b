package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ImpulseTiming;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * Speculative contacts with {@link ImpulseTiming#THIS_ITERATION} at one iteration per update: a
 * radius-0.1 circle and a 0.16 × 0.1 box at 100 m/s move 1.7 to 2 m per iteration, ten to twenty
 * of their own sizes, so only a contact found while still apart can stop them before a
 * zero-thickness edge or line. The centre must stay on the side it started on. Before the
 * allowance counted the next iteration's motion, every such shot passed: a speculative point's
 * allowance s/(f·h) − v₀ is never below the approach speed, so it never pushed.
 */
class ThisIterationTunnellingTest {
    private static final double SPEED = 100.0;
    private static final int SHOTS = 25;

    private static int fire(WorldConfig config, Shape wall, Shape bullet, long seed) {
        Random rnd = new Random(seed);
        int stopped = 0;
        for (int shot = 0; shot < SHOTS; shot++) {
            World world = new World(config);
            world.addBody(BodyDef.staticBody(wall).withMaterial(rnd.nextDouble(), 0.3));
            double aim = (rnd.nextDouble() - 0.5) * 1.6; // from -46° to +46° off the normal
            double x = (rnd.nextDouble() - 0.5) * 8;
            Vec2 dir = new Vec2(DMath.sin(aim), -DMath.cos(aim));
            Vec2 start = new Vec2(x, 0).minus(dir.times(SPEED * config.deltaT() * (2 + rnd.nextDouble())));
            Body b = world.addBody(BodyDef.dynamic(bullet).withPosition(start.x(), start.y())
                    .withAngle(rnd.nextDouble() * 6).withVelocity(dir.x() * SPEED, dir.y() * SPEED)
                    .withMaterial(rnd.nextDouble(), 0.3));
            for (int u = 0; u < 10; u++) {
                world.update();
                double y = b.centerOfMass().y();
                int s = shot;
                int step = u;
                assertTrue(y > 0, () -> CoarseSettings.label(config) + ": " + bullet.kind() + " shot " + s
                        + " passed through the " + wall.kind() + " at update " + step + ": centre y = " + y);
            }
            stopped++;
        }
        return stopped;
    }

    @Test
    void fastSmallBodiesNeverPassAThinWallAtOneIterationPerUpdate() {
        Shape edge = new EdgeShape(new Vec2(-5, 0), new Vec2(5, 0), 0.0);
        Shape line = new LineShape(new Vec2(-5, 0), new Vec2(5, 0));
        Shape circle = CircleShape.of(0.1);
        Shape box = PolygonShape.box(0.08, 0.05);
        int shots = 0;
        long seed = 1;
        for (WorldConfig config : CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1)) {
            shots += fire(config, edge, circle, seed++);
            shots += fire(config, line, circle, seed++);
            shots += fire(config, edge, box, seed++);
            shots += fire(config, line, box, seed++);
        }
        System.out.println("THIS_ITERATION tunnelling at 1 iteration/update, " + SPEED + " m/s: " + shots
                + " shots, none passed");
    }
}
