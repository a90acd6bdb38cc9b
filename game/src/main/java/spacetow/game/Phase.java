package spacetow.game;

/** Where a game session is in its level. */
public enum Phase {
    /** The player flies (the ship may still be frozen at its start, waiting for the first directional input). */
    PLAYING,
    /** The ship or payload was destroyed; the next fresh key press respawns both. */
    CRASHED,
    /** The payload crossed the finish line; physics carries on until the level is complete. */
    WON,
    /** The last level is complete; input is ignored. */
    COMPLETE
}
