package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.Locale;
import spacetow.game.SessionState;
import spacetow.trace.proto.KeyframeSession;

/**
 * A game session's own state ({@link SessionState}) as the typed {@code spacetow.KeyframeSession}
 * message of a format-2 keyframe, and that message as format 1's {@code session} object, which
 * {@link SessionCodec} reads in both formats. Format 1's object is written through the message
 * too, so the two formats share one list of fields.
 */
final class KeyframeSessionProto {
    private KeyframeSessionProto() {
    }

    /** The message for {@code s}. */
    static KeyframeSession of(SessionState s) {
        KeyframeSession.Builder m = KeyframeSession.newBuilder().setUpdate(s.update()).setLevelIndex(s.levelIndex())
                .setPhase(s.phase().name().toLowerCase(Locale.ROOT)).setShipId(s.shipId())
                .setPayloadId(s.payloadId()).addAllDebrisIds(s.debrisIds()).addAllDebrisBorn(s.debrisBorn()).setRopeId(s.ropeId())
                .setRopeLength(s.ropeLength()).setShipFrozen(s.shipFrozen()).setPayloadFrozen(s.payloadFrozen())
                .setWinUpdate(s.winUpdate()).setLevelFuel(s.levelFuel()).setTotalFuel(s.totalFuel())
                .addAllShownInterludes(s.shownInterludes()).setCameraCenter(EventProto.point(s.cameraCenter()))
                .setCameraTarget(s.cameraTarget().name().toLowerCase(Locale.ROOT))
                .setPreviousInput(s.previousInput().bits());
        if (s.crashSite() != null) {
            m.setCrashSite(EventProto.point(s.crashSite()));
        }
        return m.build();
    }

    /** The message a format-1 {@code session} object describes ({@code trace upgrade}). */
    static KeyframeSession fromJson(JsonNode session, String where) {
        return of(SessionCodec.read(session, where));
    }

    /** Writes {@code s} as the format-1 {@code session} object: doubles as raw bits, ids of absent things null. */
    static void writeJson(JsonGenerator g, KeyframeSession s) throws IOException {
        g.writeStartObject();
        g.writeNumberField("update", s.getUpdate());
        g.writeNumberField("levelIndex", s.getLevelIndex());
        g.writeStringField("phase", s.getPhase());
        id(g, "shipId", s.getShipId());
        id(g, "payloadId", s.getPayloadId());
        g.writeArrayFieldStart("debrisIds");
        for (int id : s.getDebrisIdsList()) {
            g.writeNumber(id);
        }
        g.writeEndArray();
        if (s.getDebrisBornCount() > 0 && s.getDebrisBornCount() == s.getDebrisIdsCount()) {
            g.writeArrayFieldStart(SessionCodec.DEBRIS_BORN);
            for (int update : s.getDebrisBornList()) {
                g.writeNumber(update);
            }
            g.writeEndArray();
        }
        id(g, "ropeId", s.getRopeId());
        bits(g, "ropeLength", s.getRopeLength());
        g.writeBooleanField("shipFrozen", s.getShipFrozen());
        g.writeBooleanField("payloadFrozen", s.getPayloadFrozen());
        g.writeFieldName("crashSite");
        if (s.hasCrashSite()) {
            point(g, s.getCrashSite());
        } else {
            g.writeNull();
        }
        g.writeNumberField("winUpdate", s.getWinUpdate());
        bits(g, "levelFuel", s.getLevelFuel());
        bits(g, "totalFuel", s.getTotalFuel());
        g.writeArrayFieldStart("shownInterludes");
        for (String id : s.getShownInterludesList()) {
            g.writeString(id);
        }
        g.writeEndArray();
        g.writeFieldName("cameraCenter");
        point(g, s.getCameraCenter());
        g.writeStringField("cameraTarget", s.getCameraTarget());
        g.writeNumberField("previousInput", s.getPreviousInput());
        g.writeEndObject();
    }

    private static void id(JsonGenerator g, String name, int id) throws IOException {
        if (id == SessionState.NONE) {
            g.writeNullField(name);
        } else {
            g.writeNumberField(name, id);
        }
    }

    private static void point(JsonGenerator g, spacetow.trace.proto.Point p) throws IOException {
        g.writeStartObject();
        bits(g, "x", p.getX());
        bits(g, "y", p.getY());
        g.writeEndObject();
    }

    private static void bits(JsonGenerator g, String name, double value) throws IOException {
        g.writeStringField(name + "Bits", DoubleBits.hex(value));
    }
}
