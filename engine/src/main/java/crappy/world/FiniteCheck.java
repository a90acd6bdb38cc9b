package crappy.world;

import crappy.dynamics.Body;
import crappy.dynamics.BodyType;
import crappy.dynamics.Connector;
import crappy.dynamics.Dynamics;
import java.util.List;

/**
 * The end-of-update guard against NaN and infinity. Checks every awake moving body's motion state
 * and every connector's length and tension, in id order, (asleep bodies are skipped: nothing changed
 * them since they were checked awake) so the first bad value reported is the same
 * on every run. Allocates nothing unless it finds one.
 */
final class FiniteCheck {
    private FiniteCheck() {
    }

    /** Throws {@link NonFiniteStateException} naming the first non-finite field found in update {@code update}. */
    static void check(long update, Dynamics dynamics, List<Connector> connectors) {
        for (int i = 0, n = dynamics.movingCount(); i < n; i++) {
            Body b = dynamics.moving(i);
            if (b.type() != BodyType.STATIC) {
                checkBody(update, b);
            }
        }
        for (int i = 0, n = connectors.size(); i < n; i++) {
            Connector c = connectors.get(i);
            require(update, "connector", c.id(), "length", c.length());
            require(update, "connector", c.id(), "tension", c.tension());
        }
    }

    private static void checkBody(long update, Body b) {
        int id = b.id();
        require(update, "body", id, "x", b.centerOfMassX());
        require(update, "body", id, "y", b.centerOfMassY());
        require(update, "body", id, "angle", b.angle());
        require(update, "body", id, "vx", b.velocityX());
        require(update, "body", id, "vy", b.velocityY());
        require(update, "body", id, "w", b.angularVelocity());
    }

    private static void require(long update, String owner, int id, String field, double value) {
        if (!Double.isFinite(value)) {
            throw new NonFiniteStateException(update, owner, id, field, value);
        }
    }
}
