; stage1.asm - the first code that runs in a packed intro (nasm, flat binary).
;
; It decodes the stage-2 stub (stage2.asm: the context-mixing decoder, flat
; and position-independent, run in .bss; pack appends the metadata) with the tiny order-0/1 model of
; model.h (pk_s1_p / pk_s1_update, coded by pk_dec_bit: this file must decode
; exactly what those C functions define), makes it executable, calls it, and
; returns into the original entry point with all loader registers restored.
; Position-independent. Its parameter block is not here but in the slack of the
; PE headers, at PARAMS_RVA (pack writes it there: the trailer below tells pack
; where, and is not part of the output); stage 1 itself is the first byte of
; .pack, at RVA 0x1000.
; Written in assembly because the C version of these few lines came to 540
; bytes; this is about two thirds of that.
BITS 32

%define PARAMS_RVA 0x1BC            ; pack.cpp's header layout (checked by pack)

%define F_TAB    0                  ; stack frame while decoding
%define F_IN     4
%define F_END    8
%define F_DST    12
%define F_DEND   16
%define F_ENTRY  20

start:
    push eax                        ; slot for the original entry point
    pushad
    call .base
.base:
    pop esi
    add esi, PARAMS_RVA - 0x1000 - (.base - start) ; esi -> params
    mov ebx, [esi + p_iat - params]
    lea eax, [esi + s_k32 - params]
    push eax
    call [ebx]                      ; GetModuleHandleA("kernel32.dll")
    lea ecx, [esi + s_vp - params]
    push ecx
    push eax
    call [ebx + 4]                  ; GetProcAddress(kernel32, "VirtualProtect")
    push eax                        ; slot for the old protection
    push esp
    push 0x40                       ; PAGE_EXECUTE_READWRITE
    push dword [esi + p_n - params]
    push dword [esi + p_dst - params]
    call eax                        ; VirtualProtect(dst, n, RWX, &old)
    pop eax
    ; frame (pushed in reverse): tab, in, end, dst, dend, entry
    push dword [esi + p_entry - params]
    mov eax, [esi + p_dst - params]
    mov edx, eax
    add eax, [esi + p_n - params]
    push eax                        ; F_DEND
    push edx                        ; F_DST
    mov eax, [esi + p_comp - params]
    mov edx, eax
    add eax, [esi + p_clen - params]
    push eax                        ; F_END
    push edx                        ; F_IN
    push dword [esi + p_tab - params] ; F_TAB
    ; coder: ebx = x1, ebp = x2, edx = x; ecx = ctx (ch = last byte, cl = partial byte with leading 1)
    xor ebx, ebx
    or ebp, -1
    xor ecx, ecx
    inc ecx
    push 4
    pop eax
.init:
    call getbyte                    ; keeps eax
    dec eax
    jnz .init
    jmp .test
.bit:
    mov esi, [esp + F_TAB]
    movzx eax, cl
    lea edi, [esi + eax * 2 + 0x20000] ; order-0 counter t[65536 + c0]
    lea esi, [esi + ecx * 2]        ; order-1 counter t[ctx]
    push esi                        ; (the frame is not used until the pops)
    push edi
    mov ax, [esi]
    add ax, [edi]
    add ax, 4096
    movzx edi, ax
    shr edi, 1                      ; p = pk_s1_p()
    mov eax, ebp
    sub eax, ebx
    shr eax, 12
    imul eax, edi
    add eax, ebx                    ; xm = x1 + ((x2 - x1) >> 12) * p
    cmp edx, eax
    ja .zero
    mov ebp, eax                    ; y = 1: x2 = xm
    xor eax, eax
    inc eax
    jmp .upd
.zero:
    lea ebx, [eax + 1]              ; y = 0: x1 = xm + 1
    xor eax, eax
.upd:                               ; pk_s1_update(), eax = y
    pop esi
    call count
    pop esi
    call count
    shr eax, 1                      ; CF = y
.shift:
    rcl cl, 1                       ; c0 = c0 << 1 | y; carry out: byte complete
    jnc .norm
    mov esi, [esp + F_DST]
    mov [esi], cl
    inc dword [esp + F_DST]
    mov ch, cl                      ; c1 = byte
    mov cl, 1
.norm:
    mov eax, ebx
    xor eax, ebp
    shr eax, 24
    jnz .test
    shl ebx, 8
    shl ebp, 8
    or ebp, 0xFF
    call getbyte
    jmp .norm
.test:
    mov eax, [esp + F_DST]
    cmp eax, [esp + F_DEND]
    jb .bit
    call [esp + F_ENTRY]            ; stage 2: returns the original entry point
    add esp, 24
    mov [esp + 32], eax
    popad
    ret

; pk_s1_count(): counter [esi] (p - 2048), y = eax (kept)
count:
    mov di, [esi]
    add di, 2048
    movzx edi, di                   ; p
    test eax, eax
    jz .down
    neg edi
    add edi, 4096
    shr edi, 2
    add [esi], di                   ; p += (4096 - p) >> 2
    ret
.down:
    shr edi, 2
    sub [esi], di                   ; p -= p >> 2
    ret

; x = x << 8 | next input byte (0 past the end)
getbyte:
    shl edx, 8
    mov esi, [esp + 4 + F_IN]
    cmp esi, [esp + 4 + F_END]
    jae .done
    mov dl, [esi]
    inc dword [esp + 4 + F_IN]
.done:
    ret

; The parameter block, in the headers at PARAMS_RVA (stage2.asm reads p_iat and
; the two strings too: pack writes them in this layout)
p_comp  equ 0                       ; compressed stage 2
p_clen  equ 4
p_dst   equ 8                       ; where stage 2 runs (in .bss)
p_n     equ 12
p_tab   equ 16                      ; 65536 + 256 zeroed counters
p_iat   equ 20                      ; [GetModuleHandleA, GetProcAddress]
p_entry equ 24                      ; stage 2 entry
s_k32   equ 28                      ; "kernel32.dll", 0
s_vp    equ 28 + 13                 ; "VirtualProtect", 0
params  equ 0

; trailer for pack (stripped from the output): where the parameter block goes
    dd 0x31534B50                   ; 'PKS1'
    dd PARAMS_RVA
