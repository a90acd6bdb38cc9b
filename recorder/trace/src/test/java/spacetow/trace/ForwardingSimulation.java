package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.ContactPoint;
import crappy.dynamics.ContactPoints;
import crappy.world.BodyStates;
import crappy.world.WorldConfig;
import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.util.List;
import java.util.Optional;
import spacetow.game.GameEvent;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;

/** A simulation that hands everything to another one: tests override {@link #step} to pace or break a run. */
abstract class ForwardingSimulation implements Simulation {
    final Simulation inner;

    ForwardingSimulation(Simulation inner) {
        this.inner = inner;
    }

    @Override
    public List<GameEvent> step(InputFrame frame) {
        return inner.step(frame);
    }

    @Override
    public String kind() {
        return inner.kind();
    }

    @Override
    public WorldConfig config() {
        return inner.config();
    }

    @Override
    public WorldSnapshot snapshot() {
        return inner.snapshot();
    }

    @Override
    public void readBodies(BodyStates into) {
        inner.readBodies(into);
    }

    @Override
    public List<ContactPoint> contactPoints() {
        return inner.contactPoints();
    }

    @Override
    public void readContactPoints(ContactPoints into) {
        inner.readContactPoints(into);
    }

    @Override
    public long stateHash() {
        return inner.stateHash();
    }

    @Override
    public String role(int id, int tags) {
        return inner.role(id, tags);
    }

    @Override
    public WorldState captureWorld() {
        return inner.captureWorld();
    }

    @Override
    public Optional<SessionState> captureSession() {
        return inner.captureSession();
    }

    @Override
    public boolean canRestore(JsonNode keyframe) {
        return inner.canRestore(keyframe);
    }

    @Override
    public void restore(JsonNode keyframe, String where) {
        inner.restore(keyframe, where);
    }
}
