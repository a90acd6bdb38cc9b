package spacetow.game;

import crappy.dynamics.Body;
import crappy.dynamics.Connector;
import crappy.world.WorldState;
import java.util.function.IntFunction;

/**
 * The engine state a resumed session restores, built on the bodies and connectors the session has
 * just rebuilt: a stored state names them by id, and an engine state holds the objects themselves.
 * Each body's user data and callbacks must be taken from the rebuilt body (they are the session's
 * own, and a stored state cannot hold them).
 */
@FunctionalInterface
public interface WorldStateSource {
    /**
     * The state, with {@code bodies} and {@code connectors} giving the rebuilt object for an id
     * (null when the rebuilt session has none).
     */
    WorldState resolve(IntFunction<Body> bodies, IntFunction<Connector> connectors);
}
