package crappy.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.RevoluteJointDef;
import crappy.geometry.CircleShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import org.junit.jupiter.api.Test;

/**
 * {@link World#readBodies} and {@link BodyStates#copy} hold exactly the values of the snapshot
 * (doubles compared by their bits, shapes by identity), for static, dynamic and kinematic bodies,
 * a connector and a joint, after updates that changed every moving value.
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
