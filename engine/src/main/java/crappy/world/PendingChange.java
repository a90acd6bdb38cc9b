package crappy.world;

import crappy.dynamics.Body;
import crappy.dynamics.Connector;

/** A queued add or remove, applied at the next documented point of the update (see {@link World}). */
sealed interface PendingChange {
    record AddBody(Body body) implements PendingChange {
    }

    record RemoveBody(Body body) implements PendingChange {
    }

    record AddConnector(Connector connector) implements PendingChange {
    }

    record RemoveConnector(Connector connector) implements PendingChange {
    }
}
