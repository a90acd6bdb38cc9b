package crappy.world;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.BodyState;
import crappy.dynamics.Connector;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.ConnectorState;
import crappy.dynamics.DynamicsState;
import crappy.dynamics.JointsState;
import crappy.geometry.CircleShape;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;

/**
 * A captured state rebuilt in a new world, as a trace keyframe is: bodies and connectors created
 * under their captured ids ({@link World#addBodyWithId}, {@link World#addConnectorWithId}), the
 * ids of those that had left skipped, then restored. The rebuilt world gives out the same ids and
 * continues with the same hashes as the original.
 */
class RebuildWithIdsTest {
    private static final CircleShape DISC = CircleShape.of(0.5);

    private static BodyDef disc(double x) {
        return BodyDef.dynamic(DISC).withPosition(x, 0.0);
    }

    @Test
    void aRebuiltWorldGivesOutTheSameIdsAndContinuesBitForBit() {
        World original = new World();
        List<Body> bodies = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            bodies.add(original.addBody(disc(2.0 * i)));
        }
        original.addConnector(ConnectorDef.between(bodies.get(0), bodies.get(1), 2.0));
        Connector kept = original.addConnector(ConnectorDef.between(bodies.get(2), bodies.get(4), 4.0));
        original.update();
        original.removeBody(bodies.get(1));
        original.removeBody(bodies.get(3));
        original.update();
        WorldState captured = original.capture();

        World rebuilt = new World();
        Map<Integer, Body> byId = new TreeMap<>();
        for (int id : List.of(0, 2, 4)) {
            byId.put(id, rebuilt.addBodyWithId(id, disc(2.0 * id)));
        }
        Connector rope = rebuilt.addConnectorWithId(kept.id(), ConnectorDef.between(byId.get(2), byId.get(4), 4.0));
        rebuilt.restore(onto(captured, byId, rope));

        assertEquals(original.addBody(disc(20.0)).id(), rebuilt.addBody(disc(20.0)).id(), "next body id");
        assertEquals(original.addConnector(ConnectorDef.between(bodies.get(0), bodies.get(2), 4.0)).id(),
                rebuilt.addConnector(ConnectorDef.between(byId.get(0), byId.get(2), 4.0)).id(), "next connector id");
        for (int u = 1; u <= 50; u++) {
            assertEquals(original.update(), rebuilt.update(), "hash after update " + u + " past the restore");
        }
    }

    @Test
    void idsSkippedAreNeverGivenOut() {
        World world = new World();
        assertEquals(3, world.addBodyWithId(3, disc(0.0)).id());
        assertEquals(4, world.addBody(disc(2.0)).id());
    }

    @Test
    void anIdAlreadyGivenOutIsRejected() {
        World world = new World();
        world.addBody(disc(0.0));
        world.addBody(disc(2.0));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> world.addBodyWithId(1, disc(4.0)));
        assertEquals("body id 1 is already given out: the next free body id is 2", e.getMessage());
    }

    /** {@code state} with each body and connector replaced by the rebuilt one of the same id. */
    private static WorldState onto(WorldState state, Map<Integer, Body> bodies, Connector connector) {
        List<BodyState> bodyStates = new ArrayList<>();
        for (BodyState b : state.dynamics().bodies()) {
            Body body = bodies.get(b.body().id());
            bodyStates.add(new BodyState(body, b.centerX(), b.centerY(), b.angle(), b.vx(), b.vy(), b.w(),
                    b.pendingForceX(), b.pendingForceY(), b.pendingTorque(), b.positionFrozen(), b.rotationFrozen(),
                    b.intangible(), b.tags(), b.canCollideWith(), body.userData(), body.callbacks(), b.asleep(),
                    b.stillTime()));
        }
        List<ConnectorState> connectorStates = new ArrayList<>();
        for (ConnectorState c : state.dynamics().connectors()) {
            assertEquals(connector.id(), c.connector().id());
            connectorStates.add(new ConnectorState(connector, c.length(), c.tension()));
        }
        DynamicsState dynamics = new DynamicsState(bodyStates, connectorStates, state.dynamics().nextBodyId(),
                state.dynamics().nextConnectorId(), JointsState.EMPTY);
        return new WorldState(dynamics, state.contacts(), state.updateCount(), state.timeBase(), state.timeBaseCount(),
                state.timeDeltaT(), state.stateHash(), state.config());
    }
}
