package crappy.draw;

/** Debug-draw colours (0xRRGGBB), one per body kind and overlay, chosen to stand apart on the dark background. */
public final class Palette {
    public static final int STATIC = 0xb0b0b0;
    public static final int DYNAMIC = 0x40c0ff;
    /** A dynamic body asleep ({@link crappy.dynamics.SleepSettings}): the dynamic blue, dimmed and greyed. */
    public static final int ASLEEP = 0x406c80;
    public static final int KINEMATIC = 0xff60ff;
    public static final int INTANGIBLE = 0x606060;
    public static final int AABB = 0xffffff;
    public static final int EDGE_NORMAL = 0x909090;
    public static final int VELOCITY = 0xff3030;
    public static final int ORIENTATION = 0x4060ff;
    public static final int INCIRCLE = 0x80ff80;
    public static final int JOINT = 0xffa030;
    public static final int BACKGROUND = 0x101018;

    private Palette() {
    }
}
