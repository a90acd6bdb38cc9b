package crappy.draw;

/** Debug-draw colours (0xRRGGBB), after the seed's screenshots. */
final class Palette {
    static final int STATIC = 0xb0b0b0;
    static final int DYNAMIC = 0x40c0ff;
    /** A dynamic body asleep ({@link crappy.dynamics.SleepSettings}): the dynamic blue, dimmed and greyed. */
    static final int ASLEEP = 0x406c80;
    static final int KINEMATIC = 0xff60ff;
    static final int INTANGIBLE = 0x606060;
    static final int AABB = 0xffffff;
    static final int EDGE_NORMAL = 0x909090;
    static final int VELOCITY = 0xff3030;
    static final int ORIENTATION = 0x4060ff;
    static final int INCIRCLE = 0x80ff80;
    static final int BACKGROUND = 0x101018;

    private Palette() {
    }
}
