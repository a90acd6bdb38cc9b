package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.KinematicScript;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * A kinematic platform follows its script to the bit: after every update its origin and angle are
 * exactly the script's closed form p_k + v_k·(t − t_k) at the world's time, it stands exactly on
 * each waypoint at the waypoint's time, and it rests at the last pose afterwards. A box riding on it
 * does not disturb it (a kinematic body takes no impulse).
 */
class ScriptedPlatformTest {
    @Test
    void waypointPlatformIsOnItsScriptAtEveryUpdateToTheBit() {
        World world = new World(WorldConfig.DEFAULT);
        List<KinematicScript.Waypoint> waypoints = List.of(new KinematicScript.Waypoint(1.0, 3.0, 0.0, 0.0),
                new KinematicScript.Waypoint(1.7, 3.0, 2.0, 0.5), new KinematicScript.Waypoint(3.0, -1.0, 0.25, 0.0));
        Body platform = world.addBody(BodyDef.kinematic(PolygonShape.box(1.0, 0.1))
                .withScript(KinematicScript.ofWaypoints(0.0, 0.0, 0.0, waypoints)));
        world.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(0.0, 0.35));
        double[] starts = {0.0, 1.0, 1.7, 3.0};
        double[][] poses = {{0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, {3.0, 2.0, 0.5}, {-1.0, 0.25, 0.0}};
        for (int u = 0; u < 200; u++) {
            world.update();
            double t = world.time();
            int k = 0;
            while (k < 3 && starts[k + 1] <= t) {
                k++;
            }
            double[] expected = expectedPose(starts, poses, k, t);
            String where = "update " + world.updateCount() + " at t = " + t;
            assertEquals(Double.doubleToRawLongBits(expected[0]), Double.doubleToRawLongBits(platform.positionX()), where);
            assertEquals(Double.doubleToRawLongBits(expected[1]), Double.doubleToRawLongBits(platform.positionY()), where);
            assertEquals(Double.doubleToRawLongBits(expected[2]), Double.doubleToRawLongBits(platform.angle()), where);
            if (t == 1.0 || t == 3.0) {
                assertEquals(poses[k][0], platform.positionX(), 0.0, "on waypoint, " + where);
            }
        }
        assertEquals(0.0, platform.velocity().length(), 0.0, "at rest after the script");
    }

    @Test
    void velocitySegmentsAreIntegratedInClosedFormNotStepByStep() {
        World world = new World(WorldConfig.DEFAULT);
        KinematicScript script = KinematicScript.ofVelocities(1.0, 2.0, 0.0,
                List.of(new KinematicScript.Segment(0.5, 0.3, 0.0, 0.0), new KinematicScript.Segment(1.0, 0.0, -0.1, 0.2)));
        Body platform = world.addBody(BodyDef.kinematic(PolygonShape.box(0.5, 0.1)).withScript(script));
        for (int u = 0; u < 100; u++) {
            world.update();
            double t = world.time();
            double x;
            double y;
            double a;
            if (t < 0.5) {
                x = 1.0 + 0.3 * t;
                y = 2.0;
                a = 0.0;
            } else if (t < 1.5) {
                x = 1.0 + 0.3 * 0.5;
                y = 2.0 + -0.1 * (t - 0.5);
                a = 0.2 * (t - 0.5);
            } else {
                x = 1.0 + 0.3 * 0.5;
                y = 2.0 + -0.1 * 1.0;
                a = 0.2 * 1.0;
            }
            String where = "update " + world.updateCount();
            assertEquals(Double.doubleToRawLongBits(x), Double.doubleToRawLongBits(platform.positionX()), where);
            assertEquals(Double.doubleToRawLongBits(y), Double.doubleToRawLongBits(platform.positionY()), where);
            assertEquals(Double.doubleToRawLongBits(a), Double.doubleToRawLongBits(platform.angle()), where);
        }
    }

    private static double[] expectedPose(double[] starts, double[][] poses, int k, double t) {
        if (k == 3) {
            return poses[3];
        }
        double dt = starts[k + 1] - starts[k];
        double[] v = new double[3];
        double[] p = new double[3];
        for (int i = 0; i < 3; i++) {
            v[i] = (poses[k + 1][i] - poses[k][i]) / dt;
            p[i] = poses[k][i] + v[i] * (t - starts[k]);
        }
        return p;
    }
}
