package spacetow.desktop;

/**
 * How a frame is drawn, chosen by the user rather than by the simulation.
 *
 * @param debug draw the engine's debug overlay (AABBs, normals, incircles, velocity and
 *     orientation lines, rope hue by stretch, the invisible finish line)
 * @param muted sound is off (shown in the HUD)
 * @param fitLevel show the whole level instead of following the camera (level pictures)
 */
record RenderOptions(boolean debug, boolean muted, boolean fitLevel) {
    static final RenderOptions PLAIN = new RenderOptions(false, false, false);

    RenderOptions withDebug(boolean on) {
        return new RenderOptions(on, muted, fitLevel);
    }

    RenderOptions withMuted(boolean on) {
        return new RenderOptions(debug, on, fitLevel);
    }
}
