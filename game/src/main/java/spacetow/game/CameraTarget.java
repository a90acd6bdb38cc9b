package spacetow.game;

/** What the camera is following. */
public enum CameraTarget {
    /** The ship, while it flies (also while it waits frozen at its start). */
    SHIP,
    /** The payload, after the win, as physics carries it off. */
    PAYLOAD,
    /** Where the ship or payload crashed, until respawn. */
    CRASH_SITE
}
