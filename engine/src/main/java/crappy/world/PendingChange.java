package crappy.world;

import crappy.dynamics.Body;
import crappy.dynamics.Connector;
import crappy.dynamics.Joint;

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

    record AddJoint(Joint joint) implements PendingChange {
    }

    record RemoveJoint(Joint joint) implements PendingChange {
    }
}
