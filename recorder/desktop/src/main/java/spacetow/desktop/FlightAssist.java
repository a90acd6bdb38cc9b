package spacetow.desktop;

import java.util.regex.Matcher;
import java.util.regex.Pattern;
import spacetow.level.LevelDef;
import spacetow.level.SceneFiles;
import spacetow.trace.RunInfo;

/**
 * The optional flight assist chosen on the title screen: the level is played with
 * {@code "assist": {"angularDamping": 3}} added to its {@code game} object, so the ship's spin
 * decays by 6 % per update once the turn keys are let go (and turning tops out near 2 rad/s).
 * The assist is part of the level's text, which a trace embeds whole: a recording made with it
 * replays with it, bit for bit, and the default game stays the seed's undamped one.
 */
final class FlightAssist {
    /** Damping rate of the assist, per second. */
    static final double ANGULAR_DAMPING = 3.0;
    private static final Pattern GAME_OBJECT = Pattern.compile("\"game\"\\s*:\\s*\\{");

    private FlightAssist() {
    }

    /** {@code run} with the assist written into its level text. */
    static RunInfo applied(RunInfo run) {
        Matcher m = GAME_OBJECT.matcher(run.sourceText());
        if (!m.find()) {
            throw new IllegalStateException(run.sourceFile() + " has no \"game\" object to add the flight assist to");
        }
        String text = run.sourceText().substring(0, m.end()) + "\n    \"assist\": { \"angularDamping\": "
                + ANGULAR_DAMPING + " }," + run.sourceText().substring(m.end());
        LevelDef level = SceneFiles.parseLevel(run.sourceFile(), text);
        if (level.shipAngularDamping() != ANGULAR_DAMPING) {
            throw new IllegalStateException(run.sourceFile() + ": the flight assist did not take");
        }
        return new RunInfo(run.kind(), run.sourceFile(), text, run.config(), run.seed(), run.inputSource(),
                run.inputSha256());
    }
}
