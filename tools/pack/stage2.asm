; stage2.asm - stage 2 of the packed intro's start-up: the decompressor
; (nasm, flat binary, position-independent).
;
; A hand translation of model.h's decoder (pk_init, pk_part, pk_byte_ctx,
; pk_x86_parse, pk_predict, pk_update, pk_dec_*, pk_x86 inverse) plus the
; loader steps (the C stub.c this replaced).  model.h stays the reference: pack encodes
; and verifies with it, and the tests run this file under Wine on packed
; corpora and compare the results with the originals, so any divergence from
; model.h shows up as a failing test.  Tables are not duplicated: pack copies
; PK_OP1, PK_OP2 and the squash knots (pk_squash((k-16)*128)) from model.h
; into the parameter block below.  Only IMM_SIZE[] and the 0F field table of
; pk_x86_parse are repeated here (12 bytes).
;
; Called by stage 1 (which restores every register afterwards); returns the
; original entry point in eax.  Steps: VirtualProtect the original image RWX,
; build the model tables, decode all parts into the history buffer, copy the
; segments out, undo the x86 filter, fill the IATs from the name list, set the
; original section protections.
;
; The model memory (p_mem bytes: counters, match table, mixers, stretch table,
; history) comes from VirtualAlloc and goes back with VirtualFree before stage 2
; returns: the intro does not keep the packer's ~33 MB. The state block lives in
; the PK_MODEL_RESERVE zeroed bytes of .bss in front of this code (stage 1
; decodes stage 2 to .bss + PK_MODEL_RESERVE), addressed from ebp = block + 128.
;
; Every call that can fail for a reason outside the exe is checked: VirtualAlloc,
; VirtualProtect, and LoadLibraryA / GetProcAddress for the intro's imports. On
; failure `fail` shows a message box whose text is the name of what failed (the
; DLL, the function, or for an import by ordinal its DLL) and exits with code 1.
; The kernel32 functions stage 2 resolves for itself exist in every kernel32.
BITS 32

%assign _o -128
%macro VAR 2
%assign %1 _o
%assign _o _o + %2
%endmacro
VAR S_ht, 4         ; counters, 2^tbits dwords
VAR S_mt, 4         ; match table
VAR S_w, 4          ; mixer weights
VAR S_st, 4         ; stretch table
VAR S_buf, 4        ; history
VAR S_sh, 4         ; 32 - tbits
VAR S_mem, 4        ; the model memory (VirtualAlloc)
VAR S_salt, 4
VAR S_pos, 4
VAR S_c0, 4
VAR S_c1, 4
VAR S_bits, 4
VAR S_xop, 4
VAR S_nin, 4
VAR S_nm, 4         ; number of mixers, 1 or 2
VAR S_dot, 12       ; the mixers' outputs, then 256: the final mixer's inputs (model.h: dot)
VAR S_pm, 8
VAR S_ws, 8         ; weight set of each mixer (byte offset into w)
VAR S_mptr, 4
VAR S_mlen, 4
VAR S_midx, 4
VAR S_x1, 4         ; arithmetic decoder
VAR S_x2, 4
VAR S_x, 4
VAR S_in, 4
VAR S_end, 4
VAR S_hdr, 4        ; StubHdr (see pack.cpp: oep base size tbits origbase N nparts nseg nprot coff clen)
VAR S_par, 4        ; p_blob
VAR S_gpa, 4
VAR S_lla, 4
VAR S_vp, 4
VAR S_vf, 4
VAR S_k32, 4
VAR S_dll, 4        ; the DLL being imported (named by a failed ordinal)
VAR S_old, 4
VAR S_n, 4          ; context models of the part
VAR S_mask, 4       ; -> its { mask, sel } pairs
VAR S_y, 4
VAR S_pr, 4         ; protection table
VAR S_apm, 4        ; final APM: 256 x 33 u16 (model.h's apm)
VAR S_aidx, 4       ; -> the knots the prediction's bit updates (model.h: aidx, aidx2,
VAR S_aidx2, 4      ;    indices); S_aidx2 must follow S_aidx (apmk)
VAR S_fw, 4         ; final mixer weights, 256 x 4 dwords
VAR S_fset, 4       ; -> the final mixer's weight set (model.h: fset, an index)
VAR S_fp, 4         ; the final mixer's probability
VAR S_opb, 4        ; operand history, 65536 bytes
VAR S_okey, 4       ; its entry for the byte to come
VAR S_xk, 1
VAR S_xrem, 1
VAR S_ximm, 1
VAR S_xo16, 1
VAR S_xmod, 1
VAR S_limit, 1      ; limit lr mix0 mix1 mml flags: the config tail, in order
VAR S_lr, 1
VAR S_mix0, 1
VAR S_mix1, 1
VAR S_mml, 1
VAR S_flags, 1      ; PK_F_X86OPS (1): structural value 3 is the operand history
VAR S_xv, 4 * 8     ; pk_byte_ctx's structural values; 0, 1, 2, 4, 5 are parser state
%define S_xs     S_xv          ; x86 state: kind << 12 | bytes left << 9 | opcode
%define S_xprev  S_xv + 4      ; the previous instruction's opcode
%define S_xmodrm S_xv + 8      ; this instruction's ModRM | 0x100, or 0
%define S_word   S_xv + 16     ; hash of the [A-Za-z0-9_] run before
%define S_xprev2 S_xv + 20     ; the opcode before the previous one
%if _o > 128
%error state block too big for disp8
%endif
%define A_h   128   ; h[16]
%define A_idx 192   ; idx[16]
%define A_msm 256   ; msm[64] (u16)
%define A_rt  384   ; rt[256] (u16)
%define A_x   896   ; x[66]: the model inputs
%define A_chk 1160  ; chk[16]: the slots' checks; ends at 1224 + 128 < PK_MODEL_RESERVE
%define NIN   66    ; PK_NIN
%define APM_ROWS (256 + 65536)

start:
    call .b
.b: pop edi
    add edi, p_blob - .b
    lea ebp, [edi - (p_blob - start) - 2048 + 128] ; the state block in front of this code
    mov [ebp + S_par], edi
    mov ebx, [edi + 8]              ; stage 1's parameter block
    mov ecx, [ebx + 20]             ; its IAT: GetModuleHandleA, GetProcAddress
    mov eax, [ecx + 4]
    mov [ebp + S_gpa], eax
    lea eax, [ebx + 28]             ; "kernel32.dll"
    push eax
    call [ecx]
    xchg eax, esi                   ; kernel32
    mov [ebp + S_k32], esi
    lea eax, [edi + s_lla - p_blob]
    push eax
    push esi
    call [ebp + S_gpa]
    mov [ebp + S_lla], eax
    lea eax, [edi + s_vf - p_blob]
    push eax
    push esi
    call [ebp + S_gpa]
    mov [ebp + S_vf], eax
    add ebx, 28 + 13                ; "VirtualProtect"
    push ebx
    push esi
    call [ebp + S_gpa]
    mov [ebp + S_vp], eax
    lea eax, [edi + s_va - p_blob]
    push eax
    push esi
    call [ebp + S_gpa]
    push 4                          ; PAGE_READWRITE
    push 0x3000                     ; MEM_COMMIT | MEM_RESERVE
    push dword [edi + 4]            ; the model memory's size
    push 0
    call eax                        ; VirtualAlloc
    mov [ebp + S_mem], eax
    lea ecx, [edi + s_va - p_blob]
    test eax, eax
    jz fail                         ; no memory
    lea esi, [edi + p_meta - p_blob]
    mov [ebp + S_hdr], esi
    lea eax, [ebp + S_old]
    push eax
    push 0x40                       ; PAGE_EXECUTE_READWRITE
    push dword [esi + 8]
    push dword [esi + 4]
    call [ebp + S_vp]
    test eax, eax
    jz vpfail

    ; ---- pk_init
    mov edi, [ebp + S_mem]          ; arena
    mov [ebp + S_ht], edi
    mov ecx, [esi + 12]             ; tbits
    mov al, 32
    sub al, cl
    mov [ebp + S_sh], al
    xor eax, eax
    mov al, 4
    shl eax, cl
    add edi, eax
    mov [ebp + S_mt], edi
    add edi, 4 << 18
    mov [ebp + S_w], edi
    add edi, 2 * 256 * NIN * 4
    mov [ebp + S_st], edi
    lea eax, [edi + 8192]
    mov [ebp + S_apm], eax
    add eax, APM_ROWS * 33 * 2
    mov [ebp + S_fw], eax
    add eax, 256 * 4 * 4
    mov [ebp + S_opb], eax
    add eax, 65536 + 8
    mov [ebp + S_buf], eax
    ; st[j] = first i in -2047..2047 with squash(i) >= j (squash(2047) = 4095,
    ; so every j < 4096 is reached and model.h's 2047 tail is empty)
    xor ebx, ebx
    mov ecx, -2047
.st:
    mov eax, ecx
    call squash
.st1:
    cmp ebx, eax
    jg .st2
    mov [edi + ebx * 2], cx
    inc ebx
    jmp .st1
.st2:
    inc ecx
    cmp ecx, 2048
    jl .st
    ; rt[i] = 131072 / (2i + 3)
    xor ecx, ecx
.rt:
    lea ebx, [ecx * 2 + 3]
    mov eax, 131072
    cdq
    div ebx
    mov [ebp + A_rt + ecx * 2], ax
    inc cl
    jnz .rt
    mov cl, 64
    lea edi, [ebp + A_msm]
    mov eax, 32768
    rep stosw
    ; APM rows: the knots << 4 (pk_init), 256 + 65536 rows
    mov edi, [ebp + S_apm]
    mov ebx, APM_ROWS
.ar:
    mov edx, [ebp + S_par]
    add edx, p_sq - p_blob
    mov cl, 33
.ak:
    movzx eax, word [edx]
    shl eax, 4
    stosw
    inc edx
    inc edx
    loop .ak
    dec ebx
    jnz .ar

    ; ---- pk_dec_init
    mov eax, [esi + p_blob - p_meta] ; the compressed stream
    mov [ebp + S_in], eax
    add eax, [esi + 36]             ; clen
    mov [ebp + S_end], eax
    or dword [ebp + S_x2], -1
    inc byte [ebp + S_c0]           ; c0 = 1 (and bits = 0) at every part start
    mov cl, 4
.di:
    call getbyte
    loop .di

    ; ---- parts: { len, cfg }*
    lea edi, [esi + 40]
    xor ebx, ebx
.part:
    mov esi, [ebp + S_hdr]
    cmp ebx, [esi + 24]
    jae .pdone
    push ebx
    mov eax, [edi]
    add eax, [ebp + S_pos]
    push eax                        ; end position of the part
    movzx ecx, byte [edi + 4]
    mov [ebp + S_n], ecx
    lea esi, [edi + 5]
    mov [ebp + S_mask], esi
    lea esi, [esi + ecx * 2]
    lea ecx, [ecx * 4 + 2]
    mov [ebp + S_nin], ecx
    lea edi, [ebp + S_limit]
    movsd
    movsw
    push esi                        ; next part
    ; pk_part
    xor eax, eax
    cmp byte [ebp + S_mix1], 0xFF
    setne al
    inc eax
    mov [ebp + S_nm], eax
    imul eax, ebx, 0x51ED27
    add eax, 0x1234567
    mov [ebp + S_salt], eax
    mov edi, [ebp + S_w]            ; each weight set: n + 2 x 22000, then zeros
    mov edx, 2 * 256                ; sets
.wi:
    mov ecx, [ebp + S_n]
    push ecx
    inc ecx
    inc ecx
    mov eax, 22000
    rep stosd
    pop eax
    push NIN - 2
    pop ecx
    sub ecx, eax
    xor eax, eax
    rep stosd
    dec edx
    jnz .wi
    mov edi, [ebp + S_fw]           ; the final mixer: 32768, 32768, 0, 0 per set
    mov dh, 1                       ; edx = 256 sets
.fi:
    mov eax, 32768
    stosd
    stosd
    xor eax, eax
    stosd
    stosd
    dec edx
    jnz .fi
    and dword [ebp + S_mlen], 0
    call byte_ctx

.dloop:
    mov eax, [ebp + S_pos]
    cmp eax, [esp + 4]
    jae near .dend

    ; ---- pk_predict
    xor ebx, ebx                    ; i
.pi:
    cmp ebx, [ebp + S_n]
    jae .pm
    mov eax, [ebp + A_h + ebx * 4]
    add eax, [ebp + S_c0]           ; hc
    imul edx, eax, 0x85EBCA6B
    shr edx, 25                     ; the slot's check
    mov [ebp + A_chk + ebx * 4], edx
    imul eax, eax, 0x9E3779B1
    mov ecx, [ebp + S_sh]
    shr eax, cl
    mov [ebp + A_idx + ebx * 4], eax
    mov esi, [ebp + S_ht]
    lea esi, [esi + eax * 4]        ; &ht[j]
    mov eax, [esi]                  ; s
    mov ecx, eax
    shr ecx, 9
    and ecx, 127
    cmp ecx, edx
    je .pk
    shl edx, 9                      ; another context's slot: it starts over
    mov [esi], edx
    xchg eax, edx
.pk:
    mov edx, eax                    ; x[i] = st[p >> 4], p >> 4 = s >> 20 ^ 0x800
    shr edx, 20
    xor dh, 8
    mov ecx, [ebp + S_st]
    movsx edx, word [ecx + edx * 2]
    lea edi, [ebp + A_x + ebx * 4]
    mov [edi], edx
    mov esi, [ebp + S_n]
    lea edi, [edi + esi * 4 + 8]    ; &x[n + 2 + i]
    shl esi, 2                      ; n * 4: from one group of inputs to the next
    mov ecx, eax
    and ecx, 127                    ; c
    push ecx                        ; newness: 256 >> min(c, 8)
    cmp cl, 8
    jbe .pn
    mov cl, 8
.pn:
    mov edx, 256
    shr edx, cl
    pop ecx
    mov [edi], edx
    xor edx, edx                    ; x[2n + 2 + i]: c ? (s & 256 ? 256 : -256) : 0
    jecxz .pb
    mov dh, 1
    test ah, 1
    jnz .pb
    neg edx
.pb:
    mov [edi + esi], edx
    xor edx, edx                    ; x[3n + 2 + i]: c >= 2 ? (s & 128 ? 128 : -128) : 0
    cmp ecx, 2
    jb .pc
    mov dl, 128
    test al, al
    js .pc
    neg edx
.pc:
    mov [edi + esi * 2], edx
    inc ebx
    jmp .pi
.pm:                                ; match model
    mov edi, [ebp + S_st]
    mov ecx, ebx                    ; n
    and dword [ebp + A_x + ecx * 4], 0
    or dword [ebp + S_midx], -1     ; model.h: 0xFFFF (no match)
    mov eax, [ebp + S_mlen]
    test eax, eax
    jz .nomatch
    mov edx, [ebp + S_buf]
    add edx, [ebp + S_mptr]
    movzx edx, byte [edx]
    inc dh                          ; eb = byte | 256
    push ecx
    push 8
    pop ecx
    sub ecx, [ebp + S_bits]
    mov ebx, edx
    shr ebx, cl
    cmp ebx, [ebp + S_c0]
    jne .mfail
    dec ecx
    shr edx, cl
    and edx, 1
    cmp eax, 31
    jbe .ml31
    push 31
    pop eax
.ml31:
    lea eax, [eax * 2 + edx]
    mov [ebp + S_midx], eax
    movzx eax, word [ebp + A_msm + eax * 2]
    shr eax, 4
    movsx eax, word [edi + eax * 2]
    pop ecx
    mov [ebp + A_x + ecx * 4], eax
    jmp .nomatch
.mfail:
    pop ecx
    and dword [ebp + S_mlen], 0
.nomatch:
    mov dword [ebp + A_x + 4 + ecx * 4], 256
    ; mixers
    xor ebx, ebx
.mk:
    movzx eax, byte [ebp + S_mix0 + ebx]
    call mixctx
    mov edx, ebx
    shl edx, 8
    add eax, edx
    imul eax, eax, NIN * 4
    mov [ebp + S_ws + ebx * 4], eax
    mov edi, [ebp + S_w]
    add edi, eax
    lea esi, [ebp + A_x]
    mov ecx, [ebp + S_nin]
    call mdot
    mov [ebp + S_dot + ebx * 4], eax
    call squash
    mov [ebp + S_pm + ebx * 4], eax
    inc ebx
    cmp ebx, [ebp + S_nm]
    jb .mk
    mov eax, [ebp + S_dot]          ; k: one mixer's output, or the final mixer's of two
    cmp bl, 2
    jne .p0
    mov dword [ebp + S_dot + 8], 256
    mov edi, [ebp + S_c0]
    shl edi, 4
    add edi, [ebp + S_fw]
    mov [ebp + S_fset], edi
    lea esi, [ebp + S_dot]
    push 3
    pop ecx
    call mdot
.p0:
    push eax
    call squash                     ; p
    mov [ebp + S_fp], eax
    pop ecx
    add ecx, 2048                   ; the APMs: s = k + 2048, j = s >> 7, w = s & 127
    mov edx, ecx
    shr ecx, 7
    and edx, 127
    lea eax, [eax * 2 + 7]          ; (2 p + 3 a + 3 a2 + 7) >> 3
    lea edi, [ebp + S_aidx]
    mov esi, [ebp + S_c0]           ; row c0
    call apmk
    movzx esi, byte [ebp + S_xop]   ; row 256 + (c0 | (xop & 255) << 8)
    inc esi
    shl esi, 8
    add esi, [ebp + S_c0]
    call apmk
    shr eax, 3
.p1:
    ; ---- pk_dec_bit, eax = p
    mov ecx, [ebp + S_x1]
    mov edx, [ebp + S_x2]
    sub edx, ecx
    shr edx, 12
    imul edx, eax
    add edx, ecx                    ; xm
    xor eax, eax
    cmp [ebp + S_x], edx
    ja .y0
    mov [ebp + S_x2], edx
    inc eax
    jmp .norm
.y0:
    inc edx
    mov [ebp + S_x1], edx
.norm:
    mov edx, [ebp + S_x1]
    xor edx, [ebp + S_x2]
    shr edx, 24
    jnz .nd
    shl dword [ebp + S_x1], 8
    shl dword [ebp + S_x2], 8
    or byte [ebp + S_x2], 0xFF
    push eax
    call getbyte
    pop eax
    jmp .norm
.nd:
    ; ---- pk_update, eax = y
    mov [ebp + S_y], eax
    xor ecx, ecx
.uc:
    cmp ecx, [ebp + S_n]
    jae .um
    mov edi, [ebp + A_idx + ecx * 4]
    shl edi, 2
    add edi, [ebp + S_ht]
    mov eax, [edi]                  ; s
    push eax
    movzx ebx, al
    and bl, 127                     ; n
    shr eax, 16
    xor ah, 0x80                    ; p
    movzx edx, word [ebp + A_rt + ebx * 2]
    test byte [ebp + S_y], 1
    jz .u0
    mov esi, 0xFFFF
    sub esi, eax
    imul esi, edx
    shr esi, 16
    add eax, esi
    jmp .u1
.u0:
    mov esi, eax
    imul esi, edx
    shr esi, 16
    sub eax, esi
.u1:
    movzx edx, byte [ebp + S_limit]
    cmp ebx, edx
    jae .u2
    inc ebx
.u2:
    xor ah, 0x80
    shl eax, 16
    or eax, ebx                     ; p << 16 | chk << 9 | y << 8 | the bit before << 7 | n
    mov edx, [ebp + A_chk + ecx * 4]
    shl edx, 9
    or eax, edx
    pop edx
    shr edx, 1
    and edx, 128
    or eax, edx
    mov edx, [ebp + S_y]
    shl edx, 8
    or eax, edx
    mov [edi], eax
    inc ecx
    jmp .uc
.um:
    mov edi, [ebp + S_aidx]         ; apm += ((y << 16) - y - apm) >> 7, apm2 ... >> 6
    mov cl, 7
    call apmu
    mov edi, [ebp + S_aidx2]
    dec ecx
    call apmu
    mov eax, [ebp + S_midx]
    test eax, eax
    js .umx
    lea edi, [ebp + A_msm + eax * 2]
    movzx eax, word [edi]
    mov edx, [ebp + S_y]
    shl edx, 16
    sub edx, eax
    sar edx, 6
    add eax, edx
    mov [edi], ax
.umx:
    cmp byte [ebp + S_nm], 2        ; the final mixer: err = ((y << 12) - fp) * 4
    jne .uf
    mov eax, [ebp + S_y]
    shl eax, 12
    sub eax, [ebp + S_fp]
    shl eax, 2
    lea esi, [ebp + S_dot]
    mov edi, [ebp + S_fset]
    push 3
    pop ecx
    call mtrain
.uf:
    xor ebx, ebx
.uk:
    mov eax, [ebp + S_y]
    shl eax, 12
    sub eax, [ebp + S_pm + ebx * 4]
    movzx edx, byte [ebp + S_lr]
    imul eax, edx                   ; err
    mov edi, [ebp + S_w]
    add edi, [ebp + S_ws + ebx * 4]
    lea esi, [ebp + A_x]
    mov ecx, [ebp + S_nin]
    call mtrain
    inc ebx
    cmp ebx, [ebp + S_nm]
    jb .uk
    ; bit / byte state
    mov eax, [ebp + S_c0]
    add eax, eax
    or eax, [ebp + S_y]
    mov [ebp + S_c0], eax
    inc dword [ebp + S_bits]
    cmp byte [ebp + S_bits], 8
    jne .dloop
    movzx eax, al
    mov edx, [ebp + S_okey]         ; operand history
    add edx, [ebp + S_opb]
    mov [edx], al
    mov edi, [ebp + S_buf]
    mov edx, [ebp + S_pos]
    mov [edi + edx], al
    inc edx
    mov [ebp + S_pos], edx
    push eax
    call x86parse
    pop eax
    mov edx, eax                    ; the word hash: [A-Za-z0-9_] continue it, others end it
    or dl, 32
    sub dl, 'a'
    cmp dl, 26
    jb .wa
    mov dl, al
    sub dl, '0'
    cmp dl, 10
    jb .wa
    cmp al, '_'
    je .wa
    and dword [ebp + S_word], 0
    jmp .wd
.wa:
    mov edx, [ebp + S_word]
    lea edx, [edx + eax + 1]
    imul edx, edx, 0x6F4F2A35
    mov [ebp + S_word], edx
.wd:
    mov [ebp + S_c1], eax
    mov dword [ebp + S_c0], 1
    and dword [ebp + S_bits], 0
    movzx ecx, byte [ebp + S_mml]
    jecxz .nomm
    mov esi, [ebp + S_buf]
    cmp dword [ebp + S_mlen], 0
    je .mz
    mov ebx, [ebp + S_mptr]
    cmp [esi + ebx], al
    jne .mz
    inc dword [ebp + S_mlen]
    inc dword [ebp + S_mptr]
    jmp .mh
.mz:
    and dword [ebp + S_mlen], 0
.mh:
    mov edx, [ebp + S_pos]
    cmp edx, ecx
    jb .nomm
    xor eax, eax
    lea edi, [esi + edx]
.mhl:
    dec edi
    movzx ebx, byte [edi]
    lea eax, [eax + ebx + 1]
    imul eax, eax, 0x6F4F2A35
    loop .mhl
    shr eax, 32 - 18
    mov edi, [ebp + S_mt]
    lea edi, [edi + eax * 4]        ; &mt[h]
    cmp dword [ebp + S_mlen], 0
    jne .mst
    mov ebx, [edi]                  ; p
    test ebx, ebx
    jz .mst
    lea ecx, [esi + ebx - 1]
    add esi, edx
    dec esi
    xor eax, eax                    ; l
.mlp:
    cmp eax, 32
    jae .mle
    cmp eax, ebx
    jae .mle
    mov dl, [ecx]
    cmp dl, [esi]
    jne .mle
    dec ecx
    dec esi
    inc eax
    jmp .mlp
.mle:
    cmp al, [ebp + S_mml]
    jb .mst
    mov [ebp + S_mlen], eax
    mov [ebp + S_mptr], ebx
.mst:
    mov eax, [ebp + S_pos]
    mov [edi], eax
.nomm:
    call byte_ctx
    jmp .dloop
.dend:
    pop edi
    pop eax
    pop ebx
    inc ebx
    jmp .part

.pdone:
    ; ---- the stream starts with the segment and protection tables
    mov ebx, [ebp + S_buf]          ; segments { va, len, flt }
    mov eax, [esi + 28]
    imul eax, eax, 12
    lea edx, [ebx + eax]
    mov [ebp + S_pr], edx           ; protections { va, size, prot }
    mov eax, [esi + 32]
    imul eax, eax, 12
    add edx, eax
    xchg edx, esi                   ; src
    mov edx, [edx + 28]
.sg:
    test edx, edx
    jz .sgd
    mov edi, [ebx]
    mov ecx, [ebx + 4]
    push edi
    rep movsb
    pop edi
    cmp dword [ebx + 8], 0
    je .sgn
    call x86inv
.sgn:
    add ebx, 12
    dec edx
    jmp .sg
.sgd:
    ; ---- imports: { iat_va, dll\0, { name\0 | 1 lo hi }*, \0 }*, 0
.imp:
    lodsd
    test eax, eax
    jz .impd
    xchg eax, edi                   ; slot
    mov [ebp + S_dll], esi
    push esi
    call [ebp + S_lla]
    mov ecx, esi
    test eax, eax
    jz fail                         ; no such DLL
    xchg eax, ebx                   ; dll
.skz:
    lodsb
    test al, al
    jnz .skz
.nm:
    movzx eax, byte [esi]
    test eax, eax
    jz .nmd
    dec eax
    jnz .byname
    movzx eax, word [esi + 1]
    add esi, 3
    jmp .gp
.byname:
    mov eax, esi
.sk2:
    inc esi
    cmp byte [esi - 1], 0
    jne .sk2
.gp:
    push eax                        ; the name (or ordinal), for a failure
    push eax
    push ebx
    call [ebp + S_gpa]
    pop ecx
    test eax, eax
    jz .gpf
    stosd
    jmp .nm
.gpf:
    cmp ecx, 0x10000
    jae fail                        ; no such function
    mov ecx, [ebp + S_dll]          ; by ordinal: name its DLL
    jmp fail
.nmd:
    inc esi
    jmp .imp
.impd:
    ; ---- original section protections
    mov ebx, [ebp + S_pr]
    mov esi, [ebp + S_hdr]
    mov edi, [esi + 32]
.pr:
    test edi, edi
    jz .prd
    lea eax, [ebp + S_old]
    push eax
    push dword [ebx + 8]
    push dword [ebx + 4]
    push dword [ebx]
    call [ebp + S_vp]
    test eax, eax
    jz vpfail
    add ebx, 12
    dec edi
    jmp .pr
.prd:
    mov esi, [esi]                  ; original entry point (VirtualFree keeps esi)
    push 0x8000                     ; MEM_RELEASE
    push 0
    push dword [ebp + S_mem]
    call [ebp + S_vf]               ; the model memory is gone
    xchg eax, esi
    ret

; VirtualProtect failed: name it
vpfail:
    mov ecx, [ebp + S_par]
    mov ecx, [ecx + 8]
    add ecx, 28 + 13                ; stage 1's "VirtualProtect"
; A message box with the name at ecx as its text (caption NULL: "Error"), then
; ExitProcess(1).
fail:
    push ecx
    mov ebx, [ebp + S_par]
    lea eax, [ebx + s_u32 - p_blob]
    push eax
    call [ebp + S_lla]              ; LoadLibraryA("user32")
    lea ecx, [ebx + s_mb - p_blob]
    push ecx
    push eax
    call [ebp + S_gpa]              ; MessageBoxA
    pop ecx
    push 0x10                       ; MB_ICONERROR
    push 0
    push ecx
    push 0
    call eax
    lea ecx, [ebx + s_ep - p_blob]
    push ecx
    push dword [ebp + S_k32]
    call [ebp + S_gpa]              ; ExitProcess
    push 1
    call eax

; pk_dot: esi = inputs, edi = weights, ecx = count (> 0) -> eax = sum((x w) >> 8) >> 8
; clamped to +-2047; clobbers ecx, edx
mdot:
    xor edx, edx
.d:
    mov eax, [esi + ecx * 4 - 4]
    imul eax, [edi + ecx * 4 - 4]
    sar eax, 8
    add edx, eax
    loop .d
    sar edx, 8
    mov eax, 2047
    cmp edx, eax
    jg .d1
    neg eax
    cmp edx, eax
    jl .d1
    xchg eax, edx
.d1:
    ret

; pk_train: esi = inputs, edi = weights, ecx = count (> 0), eax = err;
; w += (x err) >> 14 clamped to +-(2^20 - 1); clobbers ecx, edx
mtrain:
    push ebx
    mov ebx, 0xFFFFF
.t:
    mov edx, [esi + ecx * 4 - 4]
    imul edx, eax
    sar edx, 14
    add edx, [edi + ecx * 4 - 4]
    cmp edx, ebx
    jle .t1
    mov edx, ebx
.t1:
    neg ebx
    cmp edx, ebx
    jge .t2
    mov edx, ebx
.t2:
    neg ebx
    mov [edi + ecx * 4 - 4], edx
    loop .t
    pop ebx
    ret

; one APM of pk_predict: esi = row, ecx = knot j, edx = weight w; eax += 3 a; the
; nearer knot's address goes to [edi], edi += 4; clobbers ebx, esi
apmk:
    imul esi, esi, 33
    add esi, ecx
    add esi, esi
    add esi, [ebp + S_apm]          ; -> apm[row * 33 + j]
    mov ebx, edx
    shr ebx, 6
    lea ebx, [esi + ebx * 2]
    mov [edi], ebx
    scasd                           ; edi += 4 (the compare is not used)
    movzx ebx, word [esi]
    movzx esi, word [esi + 2]
    sub esi, ebx
    imul esi, edx
    shl ebx, 7
    add ebx, esi                    ; t0 (128 - w) + t1 w
    shr ebx, 11                     ; a
    add eax, ebx
    add eax, ebx
    add eax, ebx
    ret

; an APM knot at edi learns the bit: v += ((y << 16) - y - v) >> cl; clobbers eax, edx
apmu:
    movzx eax, word [edi]
    mov edx, [ebp + S_y]
    shl edx, 16
    sub edx, [ebp + S_y]
    sub edx, eax
    sar edx, cl
    add eax, edx
    mov [edi], ax
    ret

; pk_squash(eax) for eax in -2047..2047 (every caller's range: model.h's
; clamps are never reached); clobbers edx
squash:
    push ecx
    push esi
    mov esi, [ebp + S_par]
    mov ecx, eax
    and ecx, 127
    sar eax, 7
    lea esi, [esi + eax * 2 + p_sq - p_blob + 32]
    movzx edx, word [esi + 2]
    movzx eax, word [esi]
    sub edx, eax
    imul edx, ecx                   ; t0 (128 - w) + t1 w = 128 t0 + (t1 - t0) w
    shl eax, 7
    lea eax, [eax + edx + 64]
    shr eax, 7
    pop esi
    pop ecx
    ret

; x = x << 8 | next input byte (0 past the end); clobbers eax, edx
getbyte:
    mov edx, [ebp + S_in]
    xor eax, eax
    cmp edx, [ebp + S_end]
    jae .z
    mov al, [edx]
    inc dword [ebp + S_in]
.z:
    shl dword [ebp + S_x], 8
    or [ebp + S_x], eax
    ret

; pk_mixctx(eax = selector) -> eax; clobbers edx
mixctx:
    mov edx, [ebp + S_bits]
    dec eax
    jnz .m2
    mov eax, [ebp + S_c0]
    ret
.m2:
    dec eax
    jnz .m3
    mov eax, [ebp + S_c1]
    ret
.m3:
    dec eax
    jnz .m4
    mov eax, [ebp + S_mlen]
    cmp eax, 15
    jbe .m3a
    push 15
    pop eax
.m3a:
    lea eax, [eax * 8 + edx]
    ret
.m4:
    dec eax
    jnz .m5
    mov eax, [ebp + S_c1]
    shr eax, 3
    shl edx, 5
    add eax, edx
    ret
.m5:
    dec eax
    jnz .m0
    movzx eax, byte [ebp + S_xrem]
    cmp al, 3
    jbe .m5a
    mov al, 3
.m5a:
    lea eax, [eax + edx * 4]
    movzx edx, byte [ebp + S_xk]
    shl edx, 5
    add eax, edx
    ret
.m0:
    xor eax, eax
    ret

; pk_byte_ctx; clobbers all but ebp
byte_ctx:
    mov eax, [ebp + S_xs]           ; the computed structural values: 3, 6, 7
    imul eax, eax, 0x9E3779B1       ; operand history entry: (xs * k1 ^ xmodrm * k2) >> 16
    imul edx, [ebp + S_xmodrm], 0x85EBCA6B
    xor eax, edx
    shr eax, 16
    mov [ebp + S_okey], eax
    test byte [ebp + S_flags], 1
    jnz .bx
    mov eax, [ebp + S_pos]          ; 3: the column
    and eax, 3
    jmp .b3
.bx:
    add eax, [ebp + S_opb]          ; 3 with PK_F_X86OPS: in a displacement or immediate
    movzx eax, byte [eax]           ; (kind >= 4) opb[okey] | 0x100 | kind << 9, else 0
    movzx edx, byte [ebp + S_xk]
    shl edx, 9
    lea eax, [eax + edx + 0x100]
    cmp dh, 4 << 1
    jae .b3
    xor eax, eax
.b3:
    mov [ebp + S_xv + 12], eax
    mov eax, [ebp + S_xs]
    mov edx, eax
    shr eax, 9
    mov [ebp + S_xv + 24], eax
    and edx, 0x1FF
    mov [ebp + S_xv + 28], edx
    xor ecx, ecx
.bc:
    cmp ecx, [ebp + S_n]
    jae .ret
    mov esi, [ebp + S_mask]
    movzx edx, word [esi + ecx * 2] ; mask | sel << 8
    mov eax, [ebp + S_salt]
    add eax, ecx
    imul eax, eax, 0x9E3779B1
    add eax, edx
    mov esi, [ebp + S_buf]
    add esi, [ebp + S_pos]
    lea ebx, [ebp + S_xv]
    push ecx
    mov edi, 1                      ; 1 + (k << 8)
.hk:
    dec esi
    cmp edi, 8 << 8
    jb .hb
    mov ecx, [ebx]                  ; k >= 8: structural value k - 8
    add ebx, 4
    jmp .hm
.hb:
    movzx ecx, byte [esi]           ; k < 8: the byte at distance k + 1
.hm:
    shr edx, 1
    jnc .hn
    add eax, ecx
    add eax, edi
    imul eax, eax, 0x2F0B4C27
.hn:
    add edi, 256
    test edx, edx
    jnz .hk
    mov edx, eax
    shr edx, 15
    xor eax, edx
    pop ecx
    mov [ebp + A_h + ecx * 4], eax
    inc ecx
    jmp .bc
.ret:
    ret

; pk_x86_parse(eax = byte); clobbers all but ebp.  Registers: ecx = byte,
; al = field kind k, edx = bytes left n, ebx = parameter block.
x86parse:
    xchg eax, ecx
    mov ebx, [ebp + S_par]
    movzx eax, byte [ebp + S_xk]
    movzx edx, byte [ebp + S_xrem]
    cmp al, 6
    je .k6
    cmp al, 4
    jb .k03
    dec edx                         ; k = 4, 5: displacement / immediate bytes
    jnz .set
    sub al, 5
    je .set                         ; k = 5 done: k = 0
    jmp .nimm                       ; k = 4 done: the immediate, if any
.k03:
    cmp al, 2
    je .k2
    ja .k3
    test al, al
    jnz .k1
    mov edx, ecx                    ; k = 0: opcode (or prefix)
    shr edx, 1
    movzx edx, byte [ebx + p_op1 - p_blob + edx]
    test cl, 1
    jnz .k0o
    shr edx, 4
.k0o:
    and edx, 15
    cmp dl, 7
    jne .k0p
    cmp cl, 0x66
    jne .out
    mov byte [ebp + S_xo16], 1
    jmp .out
.k0p:                               ; an instruction starts: shift the opcode history
    mov esi, [ebp + S_xprev]
    mov [ebp + S_xprev2], esi
    mov esi, [ebp + S_xop]
    mov [ebp + S_xprev], esi
    and dword [ebp + S_xmodrm], 0
    cmp dl, 15
    jne .k0q
    mov al, 1                       ; 0F escape
.kout:
    mov [ebp + S_xk], al
    jmp .out
.k0q:
    mov [ebp + S_xop], ecx
    jmp .f
.k1:
    mov [ebp + S_xop], ecx          ; after 0F: xop = 0x100 | c
    inc byte [ebp + S_xop + 1]
    mov edx, ecx
    or dl, 2
    cmp dl, 0x3A
    mov al, 6
    je .kout
    mov edx, ecx
    shr edx, 2
    movzx edx, byte [ebx + p_op2 - p_blob + edx]
    and ecx, 3
    add ecx, ecx
    shr edx, cl
    and edx, 3
    mov dl, [ebx + f2tab - p_blob + edx]
    jmp .f
.k6:
    xor edx, edx
    cmp dword [ebp + S_xop], 0x13A
    sete dl
    or dl, 8
.f:                                 ; edx = field descriptor f
    mov esi, edx
    and edx, 7
    cmp dl, 3
    mov dl, [ebx + isz - p_blob + edx]
    jne .f1
    cmp byte [ebp + S_xo16], 0
    je .f1
    mov dl, 2
.f1:
    xchg eax, esi
    test al, 8
    jz .k5z
    mov [ebp + S_ximm], dl          ; ModRM follows, then the immediate
    mov al, 2
    jmp .n1
.k2:                                ; ModRM
    mov [ebp + S_xmodrm], ecx
    inc byte [ebp + S_xmodrm + 1]   ; | 0x100
    mov edx, ecx
    shr edx, 6
    mov [ebp + S_xmod], dl
    mov edi, [ebp + S_xop]
    sub edi, 0xF6
    cmp edi, 1
    ja .k2b                         ; (xop & 0x1FE) != 0xF6
    test cl, 0x30
    jnz .k2b
    mov dl, 1
    test edi, edi
    jz .k2a                         ; F6
    mov dl, 2
    cmp byte [ebp + S_xo16], 0
    jne .k2a
    mov dl, 4
.k2a:
    mov [ebp + S_ximm], dl
.k2b:
    cmp byte [ebp + S_xmod], 3
    je .k3
    mov edx, ecx
    and dl, 7
    cmp dl, 4
    jne .k3
    inc eax                         ; SIB follows
.n1:
    xor edx, edx
    inc edx
    jmp .set
.k3:                                ; ModRM or SIB: rm and SIB base share bits 0-2
    mov al, 4
    movzx esi, byte [ebp + S_xmod]
    xor edx, edx
    inc edx
    cmp esi, edx
    je .set
    mov dl, 4
    cmp esi, 2
    je .set
    test esi, esi
    jnz .nimm
    and cl, 7
    cmp cl, 5
    je .set
.nimm:
    movzx edx, byte [ebp + S_ximm]
.k5z:                               ; k = n ? 5 : 0
    xor eax, eax
    test edx, edx
    jz .set
    mov al, 5
.set:                               ; al = kind, edx = bytes left
    mov [ebp + S_xk], al
    mov [ebp + S_xrem], dl
    test al, al
    jnz .out
    mov [ebp + S_xo16], al
.out:
    movzx eax, byte [ebp + S_xk]
    shl eax, 3
    movzx edx, byte [ebp + S_xrem]
    cmp edx, 7
    jbe .o1
    mov dl, 7
.o1:
    or eax, edx
    shl eax, 9
    or eax, [ebp + S_xop]
    mov [ebp + S_xs], eax
    ret

; pk_x86(edi = va, [ebx + 4] bytes, rva = va - origbase, N, inverse)
x86inv:
    pushad
    mov eax, [ebp + S_hdr]
    mov esi, edi
    sub esi, [eax + 16]             ; rva - va
    mov ebp, [eax + 20]             ; N
    mov ebx, [ebx + 4]
    xor ecx, ecx
.l:
    lea eax, [ecx + 5]
    cmp eax, ebx
    ja .done
    mov al, [edi + ecx]
    xor edx, edx
    inc edx
    cmp al, 0xE8
    je .hit
    cmp al, 0xE9
    je .hit
    inc edx
    cmp al, 0x0F
    jne .no
    lea eax, [ecx + 6]
    cmp eax, ebx
    ja .no
    mov al, [edi + ecx + 1]
    and al, 0xF0
    cmp al, 0x80
    je .hit
.no:
    inc ecx
    jmp .l
.hit:
    add ecx, edx
    lea edx, [esi + ecx + 4]        ; ip
    cmp edx, ebp
    jae .skip                       ; ip >= N
    mov eax, [edi + ecx]
    add eax, edx                    ; t
    cmp eax, edx
    jb .wrap                        ; t < ip (< N + ip): t + N
    sub eax, edx
    cmp eax, ebp
    jae .skip                       ; t >= N + ip
    jmp .put                        ; t - ip
.wrap:
    add eax, ebp
.put:
    sub eax, edx                    ; x = t - ip
    mov [edi + ecx], eax
.skip:
    add ecx, 4
    jmp .l
.done:
    popad
    ret

isz:    db 0, 1, 2, 4, 3, 6, 4, 0   ; pk_x86_parse: IMM_SIZE[]
f2tab:  db 0, 8, 9, 3               ; pk_x86_parse: "\0\10\11\3"
s_lla:  db "LoadLibraryA", 0
s_va:   db "VirtualAlloc", 0
s_vf:   db "VirtualFree", 0
s_u32:  db "user32", 0              ; LoadLibraryA adds the .dll
s_mb:   db "MessageBoxA", 0
s_ep:   db "ExitProcess", 0
    align 4, db 0
magic:  dd 0x54534B50               ; 'PKST': pack finds the block by this
p_blob: dd 0                        ; metadata + compressed stream
p_mem:  dd 0                        ; bytes of model memory to allocate
p_s1:   dd 0                        ; stage 1's parameter block (p_comp)
p_op1:  times 128 db 0              ; pack copies model.h's PK_OP1 here
p_op2:  times 64 db 0               ; ... PK_OP2
p_sq:   times 33 dw 0               ; ... pk_squash((k - 16) * 128), k = 0..32
p_meta:                             ; pack appends the metadata: oep base size tbits
                                    ; origbase N nparts nseg nprot clen, { len cfg }*
