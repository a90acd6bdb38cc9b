package crappy.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.RevoluteJointDef;
import crappy.dynamics.SleepSettings;
import crappy.geometry.CircleShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import org.junit.jupiter.api.Test;

/**
 * {@link World#readBodies} and {@link BodyStates#copy} hold exactly the values of the snapshot
 * (doubles compared by their bits, shapes by identity), for static, dynamic and kinematic bodies,
 * a connector and a joint, after updates that changed every moving value; and a read-out read
 * again, which copies only the bodies restaged since its last read, still holds every value of
 * the latest snapshot while bodies sleep, join and leave, between reads of another world and
 * after a copy.
 */
class BodyStatesTest {

    @Test
    void readOutHoldsTheSnapshotsValuesBitForBit() {
        World world = new World();
        world.addBody(BodyDef.staticBody(new LineShape(new Vec2(-5, 0), new Vec2(5, 0))));
        var pivot = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)).withPosition(0, 3));
        var rod = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.05)).withPosition(0.5, 3));
        world.addJoint(RevoluteJointDef.hinge(pivot, rod, new Vec2(0, 3)));
        var ball = world.addBody(BodyDef.dynamic(CircleShape.of(0.25)).withPosition(1, 1).withTags(6, -1));
        world.addConnector(ConnectorDef.between(rod, ball, 40.0));
        world.addBody(BodyDef.kinematic(PolygonShape.box(1, 0.1)).withVelocity(0.5, 0.1));
        for (int i = 0; i < 30; i++) {
            world.update();
        }
        BodyStates read = new BodyStates();
        world.readBodies(read);
        assertHolds(world.snapshot(), read);
        BodyStates copied = new BodyStates();
        copied.copy(world.snapshot());
        assertHolds(world.snapshot(), copied);
    }

    @Test
    void readOutReadAgainHoldsEveryValueWhileBodiesSleepJoinAndLeave() {
        World world = new World(WorldConfig.DEFAULT.withSleep(SleepSettings.ON));
        world.addBody(BodyDef.staticBody(new LineShape(new Vec2(-10, 0), new Vec2(10, 0))));
        world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(-3, 0.5));
        world.addBody(BodyDef.dynamic(CircleShape.of(0.25)).withPosition(2, 4).withVelocity(-1, 0));
        World other = new World();
        other.addBody(BodyDef.dynamic(CircleShape.of(1)).withPosition(0, 9));
        BodyStates everyUpdate = new BodyStates();
        BodyStates everySeventh = new BodyStates();
        BodyStates bothWorlds = new BodyStates();
        Body joined = null;
        for (int u = 1; u <= 160; u++) {
            if (u == 40) {
                joined = world.addBody(BodyDef.dynamic(CircleShape.of(0.3)).withPosition(4, 2));
            } else if (u == 90) {
                world.removeBody(joined);
            }
            world.update();
            other.update();
            world.readBodies(everyUpdate);
            assertHolds(world.snapshot(), everyUpdate);
            if (u % 7 == 0) {
                world.readBodies(everySeventh);
                assertHolds(world.snapshot(), everySeventh);
            }
            if (u == 120) {
                everySeventh.copy(other.snapshot());
                assertHolds(other.snapshot(), everySeventh);
            }
            other.readBodies(bothWorlds);
            assertHolds(other.snapshot(), bothWorlds);
            world.readBodies(bothWorlds);
            assertHolds(world.snapshot(), bothWorlds);
        }
        assertTrue(world.snapshot().bodies().get(1).asleep(), "the box fell asleep, so later reads skipped it");
    }

    private static void assertHolds(WorldSnapshot snapshot, BodyStates states) {
        assertEquals(snapshot.bodies().size(), states.bodyCount());
        for (int i = 0; i < states.bodyCount(); i++) {
            BodySnapshot b = snapshot.bodies().get(i);
            assertEquals(b.id(), states.id(i));
            assertEquals(b.type(), states.type(i));
            assertEquals(b.tags(), states.tags(i));
            assertSame(b.shape(), states.shape(i));
            assertBits(b.x(), states.x(i));
            assertBits(b.y(), states.y(i));
            assertBits(b.angle(), states.angle(i));
            assertBits(b.vx(), states.vx(i));
            assertBits(b.vy(), states.vy(i));
            assertBits(b.w(), states.w(i));
        }
        assertEquals(snapshot.connectors().size(), states.connectorCount());
        for (int c = 0; c < states.connectorCount(); c++) {
            ConnectorSnapshot s = snapshot.connectors().get(c);
            assertBits(s.anchorAx(), states.connectorAnchorAx(c));
            assertBits(s.anchorAy(), states.connectorAnchorAy(c));
            assertBits(s.anchorBx(), states.connectorAnchorBx(c));
            assertBits(s.anchorBy(), states.connectorAnchorBy(c));
        }
        assertEquals(snapshot.joints().size(), states.jointCount());
        for (int j = 0; j < states.jointCount(); j++) {
            JointSnapshot s = snapshot.joints().get(j);
            assertEquals(s.id(), states.jointId(j));
            assertEquals(s.kind(), states.jointKind(j));
            assertEquals(s.bodyA(), states.jointBodyA(j));
            assertEquals(s.bodyB(), states.jointBodyB(j));
            assertBits(s.anchorAx(), states.jointAnchorAx(j));
            assertBits(s.anchorAy(), states.jointAnchorAy(j));
            assertBits(s.anchorBx(), states.jointAnchorBx(j));
            assertBits(s.anchorBy(), states.jointAnchorBy(j));
        }
    }

    private static void assertBits(double expected, double actual) {
        assertEquals(Double.doubleToRawLongBits(expected), Double.doubleToRawLongBits(actual));
    }
}
