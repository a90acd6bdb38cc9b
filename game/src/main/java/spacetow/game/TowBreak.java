package spacetow.game;

/** Why the tow rope went away. */
public enum TowBreak {
    /** The payload crossed the finish line: the rope breaks and physics carries on. */
    LEVEL_WON,
    /** The ship was destroyed. */
    SHIP_CRASHED,
    /** The payload was destroyed. */
    PAYLOAD_CRASHED
}
