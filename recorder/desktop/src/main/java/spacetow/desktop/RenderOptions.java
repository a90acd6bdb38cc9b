package spacetow.desktop;

/**
 * How a frame is drawn, chosen by the user rather than by the simulation.
 *
 * @param debug draw the engine's debug overlay (AABBs, normals, incircles, velocity and
 *     orientation lines, rope hue by stretch, the invisible finish line)
 * @param muted sound is off (shown in the HUD)
 * @param fitLevel show the whole level instead of following the camera (level pictures, the title screen)
 * @param prompts show the game's prompts to the player ("Tow in range: press Space", "press any
 *     key"); off in the trace viewer, where nobody plays
 * @param hud draw the HUD at all; off behind the title screen and the outcome, whose cards say it all
 */
record RenderOptions(boolean debug, boolean muted, boolean fitLevel, boolean prompts, boolean hud) {
    static final RenderOptions PLAIN = new RenderOptions(false, false, false, true, true);

    RenderOptions withDebug(boolean on) {
        return new RenderOptions(on, muted, fitLevel, prompts, hud);
    }

    RenderOptions withMuted(boolean on) {
        return new RenderOptions(debug, on, fitLevel, prompts, hud);
    }

    RenderOptions withFitLevel(boolean on) {
        return new RenderOptions(debug, muted, on, prompts, hud);
    }

    RenderOptions withHud(boolean on) {
        return new RenderOptions(debug, muted, fitLevel, prompts, on);
    }

    RenderOptions withPrompts(boolean on) {
        return new RenderOptions(debug, muted, fitLevel, on, hud);
    }
}
