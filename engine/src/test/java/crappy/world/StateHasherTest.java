package crappy.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The incremental hasher must give exactly {@link StateHash#of} for any body list, as it changes:
 * bodies added and removed, static runs, sleeping, waking, setters between updates and restores.
 */
class StateHasherTest {
    @Test
    void incrementalHashEqualsTheFormulaAsTheBodyListChanges() {
        World world = new World(WorldConfig.DEFAULT.withIterations(5));
        List<Body> walls = new ArrayList<>();
        for (int k = 0; k < 30; k++) {
            walls.add(world.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(k, -0.01 * k), new Vec2(k + 1, 0.3), 0.5))));
        }
        world.addBody(BodyDef.dynamic(CircleShape.of(0.3)).withPosition(3, 2).withVelocity(1, 0));
        for (int k = 0; k < 12; k++) {
            world.addBody(BodyDef.staticBody(CircleShape.of(0.2)).withPosition(-2 - k, 5 + 0.1 * k));
        }
        world.addBody(BodyDef.dynamic(CircleShape.of(0.3)).withPosition(6, 4).withAngularVelocity(2));
        for (int u = 0; u < 60; u++) {
            if (u == 20) {
                world.removeBody(walls.get(10));
            }
            if (u == 40) {
                world.addBody(BodyDef.staticBody(CircleShape.of(0.2)).withPosition(-40, 0));
            }
            world.update();
            assertEquals(StateHash.hex(StateHash.of(world.updateCount(), world.bodies())), StateHash.hex(world.stateHash()),
                    "update " + (u + 1));
        }
    }

    @Test
    void incrementalHashAndSnapshotFollowSleepingWakingSettersAndRestores() {
        World world = new World(WorldConfig.DEFAULT.withIterations(10).withSleep(crappy.dynamics.SleepSettings.ON));
        Body ground = world.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(-20, 0), new Vec2(20, 0), 0.5)));
        List<Body> balls = new ArrayList<>();
        for (int k = 0; k < 8; k++) {
            balls.add(world.addBody(BodyDef.dynamic(CircleShape.of(0.3)).withPosition(-6 + 1.5 * k, 0.3)));
        }
        WorldState early = null;
        for (int u = 0; u < 400; u++) {
            if (u == 100) {
                early = world.capture();
            }
            if (u == 250) {
                balls.get(3).setVelocity(0, 4); // between updates, on a body that is asleep by now
            }
            if (u == 300) {
                ground.setIntangible(true);
                ground.setIntangible(false);
            }
            if (u == 330) {
                world.restore(early);
            }
            world.update();
            assertEquals(StateHash.hex(StateHash.of(world.updateCount(), world.bodies())), StateHash.hex(world.stateHash()),
                    "update " + world.updateCount());
            assertSnapshotIsLive(world);
        }
        assertTrue(balls.stream().allMatch(Body::isAsleep), "the balls ended asleep");
    }

    private static void assertSnapshotIsLive(World world) {
        List<BodySnapshot> published = world.snapshot().bodies();
        assertEquals(world.bodies().size(), published.size());
        for (int i = 0; i < published.size(); i++) {
            Body b = world.bodies().get(i);
            BodySnapshot s = published.get(i);
            String where = "body " + b.id() + " in the snapshot of update " + world.updateCount();
            assertEquals(b.id(), s.id(), where);
            assertEquals(Double.doubleToRawLongBits(b.positionX()), Double.doubleToRawLongBits(s.x()), where);
            assertEquals(Double.doubleToRawLongBits(b.velocityY()), Double.doubleToRawLongBits(s.vy()), where);
            assertEquals(b.isAsleep(), s.asleep(), where);
            assertEquals(b.isIntangible(), s.intangible(), where);
        }
    }
}
